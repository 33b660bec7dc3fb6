"""The run page in a real browser: Debian's chromium, headless, loads a short run's index.html
from file:// and the test reads the DOM it builds (title, key numbers against summary.json, the
frame the slider shows) and a screenshot (not blank, the playback drawn in colour); then the same
page served by `orehold run --serve` while a run goes on.

usage: page_test.py OREHOLD_BINARY SOURCE_DIR WORK_DIR
Exits 77 (ctest: skipped) with a message when chromium is missing."""
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import urllib.error
import urllib.request

import matplotlib.image
import numpy as np

SKIP = 77


def chromium(args, work):
    """Runs headless chromium on the page and returns its stdout. --virtual-time-budget lets the
    page's scripts (and the frame files they load) run to the end before the dump."""
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    cmd = [exe, "--headless", "--disable-gpu", "--no-sandbox", "--disable-dev-shm-usage", "--virtual-time-budget=10000",
           "--user-data-dir=" + os.path.join(work, "profile")] + args
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        sys.exit(f"chromium failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr[-2000:]}")
    return r.stdout


class Dom(html.parser.HTMLParser):
    """Elements by id (their attributes and text), the rows of the numbers table, the title."""

    def __init__(self, text):
        super().__init__()
        self.by_id, self.rows, self.title, self._open = {}, [], "", []
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        el = {"tag": tag, "attrs": a, "text": ""}
        if "id" in a:
            self.by_id[a["id"]] = el
        if tag == "tr":
            self.rows.append([])
        if tag == "td" and self.rows:
            self.rows[-1].append(el)
        if tag not in ("input", "img", "meta", "br"):
            self._open.append(el)

    def handle_endtag(self, tag):
        while self._open:
            if self._open.pop()["tag"] == tag:
                break

    def handle_data(self, data):
        for el in self._open:
            el["text"] += data
        if self._open and self._open[-1]["tag"] == "title":
            self.title += data


def frame_time(run, k):
    with open(os.path.join(run, f"frames/frame_{k:05d}.js")) as f:
        return float(re.match(r'OREHOLD\.frame\(\d+, \{"t":([^,]+),', f.read()).group(1))


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)
    print("ok:", what)


def main():
    binary, source, work = sys.argv[1:4]
    if not (shutil.which("chromium") or shutil.which("chromium-browser")):
        print("SKIP: chromium not found (Debian package 'chromium', installed by tools/setup)")
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run = os.path.join(work, "run")
    subprocess.run([binary, "run", os.path.join(source, "scenarios/tutorial/small_box.toml"), "--quiet",
                    "--set", "output.pictures=true", "--out", run], check=True)
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(run, "frames/index.js")) as f:
        frames = int(re.match(r"OREHOLD\.frameIndex\((\d+)\);", f.read()).group(1))
    check(frames >= 3, f"the run left {frames} frames for the page")
    url = "file://" + os.path.abspath(os.path.join(run, "index.html"))

    title = summary["scenario"]["title"]
    r = summary["results"]
    expected = {"particles": r["particles"], "force balance (wall forces / weight)": r["force_balance"],
                "surface height": r["surface_height_m"], "bulk density": r["bulk_density_kg_m3"],
                "Janssen, bottom pressure": r["janssen"]["bottom_pa"] / 1e3,
                "wall time": summary["timings"]["wall_seconds"]}
    for w in r["walls"]:
        expected["mean pressure, " + w["name"]] = w["mean_normal_pressure_pa"] / 1e3
    for p in summary["timings"]["settle"]:  # the small box settles: the phase's name alone
        check(p["settled"], f"the page test's run settled its {p['phase']}")
        expected[p["phase"]] = p["simulated_s"]
    for k in (1, frames - 1):
        dom = Dom(chromium(["--dump-dom", f"{url}#frame={k}"], work))
        check(dom.title.strip() == title + " - orehold", f"frame {k}: the page's title is the scenario's ({dom.title!r})")
        check(dom.by_id["title"]["text"].strip() == title, f"frame {k}: the heading is the scenario's title")
        shown = {row[0]["text"].strip(): row[1] for row in dom.rows if len(row) >= 2}
        for name, value in expected.items():
            check(name in shown, f"the numbers table has '{name}'")
            cell = shown[name]
            exact, text = float(cell["attrs"]["data-value"]), float(cell["text"])
            check(abs(exact - value) <= 1e-12 * abs(value), f"'{name}' = {exact} is summary.json's {value}")
            check(abs(text - value) <= 1e-5 * abs(value), f"'{name}' shows {text}, summary.json {value}")
        slider = dom.by_id["frame-slider"]["attrs"]
        check(slider.get("max") == str(frames - 1), f"the slider spans frames 0 to {frames - 1}")
        check(slider.get("aria-valuenow") == str(k), f"#frame={k} moved the slider to {k}")
        check(dom.by_id["frame-shown"]["text"] == str(k), f"the page shows frame {k}")
        t = float(dom.by_id["frame-time"]["text"])
        check(abs(t - frame_time(run, k)) <= 1e-4 * max(1.0, abs(t)), f"frame {k}'s time {t} s is its file's")
        check(dom.by_id["status"]["text"].strip() == "", "no error on the page")

    # A run whose settle settle_max ended: its row says where the energy was left.
    cut = os.path.join(work, "unsettled")
    subprocess.run([binary, "run", os.path.join(source, "scenarios/tutorial/small_box.toml"), "--quiet",
                    "--set", 'procedure.settle_max="0.1 s"', "--set", "expect=[]", "--out", cut], check=True)
    with open(os.path.join(cut, "summary.json")) as f:
        phase = json.load(f)["timings"]["settle"][0]
    left = phase["energy_left_in"]
    dom = Dom(chromium(["--dump-dom", "file://" + os.path.abspath(os.path.join(cut, "index.html"))], work))
    names = [row[0]["text"].strip() for row in dom.rows if len(row) >= 2]
    want = f"settle (not settled at settle_max: 90 % of the kinetic energy in {left['particles']} particles, x "
    row = [n for n in names if n.startswith(want)]
    check(len(row) == 1, f"the unsettled run's page names where its energy was left ({want}...)")
    low = f"{left['y_m'][0]:.4g}"  # the page's 4 digits, trailing zeros dropped, as %g does
    check(f"y {low} to" in row[0], f"and its height from {low} m ({row[0]})")

    screenshot(f"{url}#frame={frames - 1}", os.path.join(work, "page.png"), work)
    served(binary, source, work)
    return 0


def screenshot(url, shot, work):
    chromium(["--window-size=1300,1400", f"--screenshot={shot}", url], work)
    img = matplotlib.image.imread(shot)[..., :3]
    check(img.shape[0] >= 1000 and img.shape[1] >= 1000, f"screenshot {img.shape[1]} x {img.shape[0]} px")
    not_white = float(np.mean(np.any(img < 0.9, axis=2)))
    check(not_white > 0.02, f"the screenshot is not blank: {100 * not_white:.1f} % of its pixels are not white")
    # The playback canvas: the discs in viridis colours (some strongly coloured pixels).
    saturated = float(np.mean(img.max(axis=2) - img.min(axis=2) > 0.3))
    check(saturated > 0.005, f"the playback is drawn in colour: {100 * saturated:.1f} % saturated pixels")
    print("screenshot:", shot)


def served(binary, source, work):
    """The same page served by `orehold run --serve 0` during a run (about 15 s of it)."""
    run = os.path.join(work, "served")
    proc = subprocess.Popen([binary, "run", os.path.join(source, "scenarios/tutorial/small_box.toml"), "--quiet",
                             "--serve", "0", "--set", 'procedure.run_after="2.5 s"', "--out", run],
                            stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stderr.readline()
        m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        check(m is not None, f"the run says where it serves: {line.strip()!r}")
        base = f"http://127.0.0.1:{m.group(1)}/"
        with urllib.request.urlopen(base) as r, open(os.path.join(run, "index.html"), "rb") as f:
            check(r.status == 200 and r.read() == f.read(), "GET / answers index.html")
        try:
            urllib.request.urlopen(base + "no_such_file.js")
            check(False, "a missing file is 404")
        except urllib.error.HTTPError as e:
            check(e.code == 404, f"a missing file is {e.code}")
        dom = Dom(chromium(["--dump-dom", base + "#frame=0"], work))
        check(proc.poll() is None, "the run was still going while the page loaded")
        check("still going" in dom.by_id["status"]["text"], "the served page says the run is going")
        check(dom.by_id["title"]["text"].strip() == "Small box", "it shows the scenario's title")
        count = int(dom.by_id["frame-count"]["text"])
        check(count >= 1, f"the served page has {count} frames so far")
        check(dom.by_id["frame-slider"]["attrs"].get("max") == str(count - 1), "its slider spans them")
        shown = int(dom.by_id["frame-shown"]["text"])
        check(0 <= shown < count, f"it shows frame {shown} (#frame=0, then the newest as they come)")
        screenshot(base + "#frame=0", os.path.join(work, "served.png"), work)
        check(proc.poll() is None, "the run was still going after the screenshot")
        check(proc.wait(timeout=240) == 0, "the served run ends normally")
    finally:
        if proc.poll() is None:
            proc.kill()
    try:
        urllib.request.urlopen(base, timeout=5)
        check(False, "the server stops with the run")
    except urllib.error.URLError:
        check(True, "the server stops with the run")


if __name__ == "__main__":
    sys.exit(main())
