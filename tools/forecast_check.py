#!/usr/bin/python3
"""The run-time forecast against the actual run, for every shipped scenario (issue 11): runs
`orehold check` (the forecast, from its calibration on this machine) and then `orehold run
--threads 1` (the forecast is a one-thread one) on each of scenarios/**/*.toml, and prints a
Markdown table: the forecasts of check and of the run (each calibrates), the run's longest (every settle
phase to settle_max), the time loop's wall time (summary.json run_time.actual_s), its CPU
time, the process's wall time, and actual/forecast; then each settle phase's simulated length,
actual against forecast (the run's summary.json timings.settle against check's phases; a * marks
one that settle_max ended unsettled), and their median ratio: the settle model's own error,
apart from the rate's. Long scenarios run shortened by the --set
of SHORTEN below; check sees the same --set, so the forecast is for the run that is made.
Exits 1 when a ratio lies outside [1/2, 2].

  tools/forecast_check.py [--bin build/orehold] [--only NAME[,NAME...]] [--keep DIR]
"""
import argparse
import json
import pathlib
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Shortened, so that the whole table takes minutes on a loaded 2-core machine, only the scenarios
# whose run as shipped check forecasts at over a minute (at b822bff on this machine: tilted_box 73 s,
# static_polygons 69 s, repose_polygons 78 s, irregular_polygons 155 s, the tilting boxes 180 and
# 190 s); the phases stay. The others run as shipped.
TILT_1S = 'procedure.events=[{type="tilt", angle="10 deg", duration="1 s", method="walls"}]'
SHIFT_1S = ('procedure.events=[{type="remove_wall", wall="left_fill"}, {type="remove_wall", wall="right_fill"}, '
            '{type="tilt", angle="5 deg", at="0.5 s", duration="1 s", method="gravity"}]')
REPOSE_400 = ["particles.count=400", 'procedure.settle_max="2 s"']
SHORTEN = {
    "tilted_box": ["particles.count=700", 'procedure.settle_max="2 s"', TILT_1S],
    "repose_polygons": REPOSE_400,
    "irregular_polygons": REPOSE_400,
    "static_polygons": ["particles.count=700", 'procedure.settle_max="2 s"'],
    "tilting_box": ['procedure.settle_max="1 s"', SHIFT_1S],
    "tilting_box_low_friction": ['procedure.settle_max="1 s"', SHIFT_1S],
}


def forecast_of(check_text):
    m = re.search(r"^\s+forecast_wall_s\s+(\S+)$", check_text, re.M)
    if not m:
        sys.exit("orehold check printed no forecast_wall_s:\n" + check_text)
    return float(m.group(1))


def forecast_settles(check_text):
    """check's settle phases, in order: their expected simulated seconds."""
    return [float(m.group(1)) for m in re.finditer(r"^\s+(?:final )?settle(?: layer \d+)?\s+(\S+) s simulated", check_text, re.M)]


def actual_settles(summary):
    """Each settle phase's simulated seconds, in order (summary.json's timings.settle), with a *
    where settle_max ended it unsettled."""
    return [(r["simulated_s"], "" if r["settled"] else "*") for r in summary["timings"]["settle"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "build" / "orehold"))
    ap.add_argument("--only", default="", help="scenario names (file stems), comma separated")
    ap.add_argument("--keep", default="", help="keep the run folders here (default: a temporary folder, removed)")
    a = ap.parse_args()
    only = set(filter(None, a.only.split(",")))
    files = sorted(p for p in (ROOT / "scenarios").rglob("*.toml") if not only or p.stem in only)
    work = pathlib.Path(a.keep or tempfile.mkdtemp(prefix="forecast_check_"))
    rows, outside, over_longest, phase_ratios = [], [], [], []
    try:
        for f in files:
            sets = SHORTEN.get(f.stem, [])
            set_args = [x for s in sets + (["expect=[]"] if sets else []) for x in ("--set", s)]
            check = subprocess.run([a.bin, "check", str(f)] + set_args, capture_output=True, text=True)
            def failed(what, stderr):  # a row saying so, and on with the others
                rows.append((f.relative_to(ROOT / "scenarios"), what + ": " + stderr.strip().replace("|", "/")))
                outside.append(str(f.relative_to(ROOT)))

            if check.returncode != 0:  # a scenario that does not read
                failed("check failed", check.stderr)
                continue
            checked = forecast_of(check.stdout)
            out = work / f.stem
            t0 = time.monotonic()
            run = subprocess.run([a.bin, "run", str(f), "--out", str(out), "--quiet", "--threads", "1"] + set_args,
                                 capture_output=True, text=True)
            process_s = time.monotonic() - t0
            if run.returncode not in (0, 5):  # 5: an expectation missed; the timing still counts
                failed(f"run exited {run.returncode}", run.stderr)
                continue
            summary = json.loads((out / "summary.json").read_text())
            settles = list(zip(actual_settles(summary), forecast_settles(check.stdout)))
            phase_ratios.extend(a / f for (a, _), f in settles if f > 0)
            rt, tm = summary["run_time"], summary["timings"]
            settle_max = summary["scenario"]["procedure"]["settle_max_s"]
            settle_share = tm["settle_time_s"] / (tm["settle_phases"] * settle_max) if tm["settle_phases"] and settle_max else 0
            forecast = rt["forecast_s"]  # the run's own calibration; check's is printed beside it
            ratio = rt["actual_s"] / forecast
            rows.append((f.relative_to(ROOT / "scenarios"), " ".join(sets), summary["derived"]["particles"], checked,
                         forecast, rt["forecast_longest_s"], rt["actual_s"], rt["cpu_s"], process_s, ratio, settle_share,
                         " ".join(f"{a:.2g}{mark}/{f:.2g}" for (a, mark), f in settles) or "-"))
            if not 0.5 <= ratio <= 2.0:
                outside.append(str(f.relative_to(ROOT)))
            if rt["actual_s"] > rt["forecast_longest_s"]:  # slower than every settle phase to settle_max: the rate missed
                over_longest.append(str(f.relative_to(ROOT)))
            print(f"{f.stem}: forecast {forecast:.3g} s, actual {rt['actual_s']:.3g} s, ratio {ratio:.2f}", file=sys.stderr)
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)
    print("| scenario | shortened by | particles | check's forecast s | run's forecast s | run's longest s | actual s (loop, wall) "
          "| CPU s | process s | actual/forecast | settle share of settle_max | settle phases s, actual/forecast |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if len(r) == 2:
            print(f"| {r[0]} | {r[1]} |||||||||||")
            continue
        print(f"| {r[0]} | {r[1] or '-'} | {r[2]} | {r[3]:.3g} | {r[4]:.3g} | {r[5]:.3g} | {r[6]:.3g} | {r[7]:.3g} | {r[8]:.3g} "
              f"| {r[9]:.2f} | {r[10]:.2f} | {r[11]} |")
    if phase_ratios:
        print(f"\nsettle phases: median actual/forecast {statistics.median(phase_ratios):.2f} over {len(phase_ratios)} "
              f"(range {min(phase_ratios):.2f} to {max(phase_ratios):.2f})")
    if outside:
        print(f"\noutside [1/2, 2]: {', '.join(outside)}")
    if over_longest:
        print(f"\nslower than the longest forecast (every settle phase to settle_max): {', '.join(over_longest)}")
    return 1 if outside else 0


if __name__ == "__main__":
    sys.exit(main())
