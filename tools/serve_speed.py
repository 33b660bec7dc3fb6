#!/usr/bin/env python3
"""The cost of `orehold run --serve`: runs a scenario alternately without and with the server,
the latter with a client that polls like the page does (run.js, frames/index.js and the newest
frame every 2 s), and prints particle-steps/s from each run's summary.json and the median ratio.

usage: tools/serve_speed.py [SCENARIO] [REPEATS] [--set key=value ...]
default: scenarios/paper/static_box.toml with 600 discs and a frame every 0.1 s, 3 repeats."""
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def poller(base, stop):
    while not stop.is_set():
        try:
            urllib.request.urlopen(base + "run.js").read()
            index = urllib.request.urlopen(base + "frames/index.js").read().decode()
            n = int(re.search(r"\((\d+)\)", index).group(1))
            urllib.request.urlopen(base + f"frames/frame_{n - 1:05d}.js").read()
        except Exception:
            pass
        stop.wait(2.0)


def run(scenario, sets, out, serve):
    cmd = [os.path.join(ROOT, "build/orehold"), "run", scenario, "--quiet", "--out", out] + sum((["--set", s] for s in sets), [])
    if not serve:
        subprocess.run(cmd, check=True)
    else:
        p = subprocess.Popen(cmd + ["--serve", "0"], stderr=subprocess.PIPE, text=True)
        port = re.search(r"127\.0\.0\.1:(\d+)", p.stderr.readline()).group(1)
        stop = threading.Event()
        t = threading.Thread(target=poller, args=(f"http://127.0.0.1:{port}/", stop))
        t.start()
        rc = p.wait()
        stop.set()
        t.join()
        if rc != 0:
            sys.exit(f"run failed ({rc})")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["timings"]["particle_steps_per_s"]


def main():
    args = [a for a in sys.argv[1:]]
    sets = []
    while "--set" in args:
        k = args.index("--set")
        sets.append(args[k + 1])
        del args[k:k + 2]
    scenario = args[0] if args else os.path.join(ROOT, "scenarios/paper/static_box.toml")
    repeats = int(args[1]) if len(args) > 1 else 3
    if not args and not sets:
        sets = ["particles.count=600", 'output.frame_every="0.1 s"']
    ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeats):
            plain = run(scenario, sets, os.path.join(tmp, f"plain{k}"), False)
            served = run(scenario, sets, os.path.join(tmp, f"served{k}"), True)
            ratios.append(served / plain)
            print(f"repeat {k + 1}: without server {plain:.4g}, with server and polling client {served:.4g} "
                  f"particle-steps/s, ratio {served / plain:.3f}", flush=True)
    print(f"median ratio (served / plain): {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
