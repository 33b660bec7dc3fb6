"""tools/roll_study.py's analysis on made-up data with known answers: the plates' inward normals of
a square section, and a fake run whose plate force is 100 N/m at rest and, during the roll,
100 + 4 (t - t0) + 20 sin(w (t - t0) - 30 deg) + 5 sin(2 w (t - t0)): creep, a first harmonic
lagging the roll by 30 deg and a second one, which the fit must take apart; the cargo's centre of
mass moved 2 mm to port; its shift detector found an onset 0.75 roll periods after t0. Then the
shift-onset amplitude's rule on made-up onsets."""
import csv
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import roll_study  # noqa: E402

work = sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
fails = []


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fails.append(f"{what}: {got} (want {want} +- {tol})")


square = {"bottom": ((0, 0), (1, 0)), "right": ((1, 0), (1, 1)), "top": ((1, 1), (0, 1)), "left": ((0, 0), (0, 1))}
n = roll_study.inward_normals(square)
for name, want in {"bottom": (0, 1), "right": (-1, 0), "top": (0, -1), "left": (1, 0)}.items():
    near(f"{name} normal x", n[name][0], want[0], 1e-12)
    near(f"{name} normal y", n[name][1], want[1], 1e-12)

# The fake run: motion from t0 = 1 s, ramp 0.5 s, duration 3 s (full amplitude over 1.5 to 3.5 s).
t0, ramp, duration, period = 1.0, 0.5, 3.0, 0.5
rows = []
for k in range(0, 5001):
    t = k * 1e-3
    w, u = 2 * math.pi / period, t - t0
    f = 100.0 + (4.0 * u + 20.0 * math.sin(w * u - math.radians(30)) + 5.0 * math.sin(2 * w * u) if t > t0 else 0.0)
    rows.append({"t_s": t, "bottom_fx_n_m": 0.0, "bottom_fy_n_m": -f})  # the cargo presses the floor down
with open(os.path.join(work, "series.csv"), "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
summary = {"timings": {"events_start_s": t0, "wall_seconds": 12.5},
           "scenario": {"motion": {"ramp_s": ramp, "duration_s": duration}},
           "results": {"particles": 40, "walls": [{"name": "bottom", "normal_force_n_m": 103.0}],
                       "shift_onset_deg": -12.0, "shift_onset_s": t0 + 0.75 * period, "shift_moved_fraction": 0.3,
                       "cargo": {"after_fill": {"centre_of_mass_m": [0.010, 0.05], "angle_left_deg": 21.0, "angle_right_deg": 24.5},
                                 "final": {"centre_of_mass_m": [0.008, 0.05]}}}}
with open(os.path.join(work, "summary.json"), "w") as fh:
    json.dump(summary, fh)
m = roll_study.run_measures(work, {"bottom": n["bottom"]}, period)
p = m["plates"]["bottom"]
near("static", p["static_n_m"], 100.0, 1e-9)
# The window is 1.5 to 3.5 s: mean 100 + 4 x 1.5 (its middle is 1.5 s after t0).
near("mean during the roll", p["mean_n_m"], 106.0, 1e-6)
near("first harmonic", p["amplitude_1_n_m"], 20.0, 1e-6)
near("its lag", p["lag_deg"], 30.0, 1e-6)
near("second harmonic", p["amplitude_2_n_m"], 5.0, 1e-6)
peak = max(100.0 + 4.0 * (k * 1e-3 - t0) + 20.0 * math.sin(2 * math.pi * (k * 1e-3 - t0) / period - math.radians(30))
           + 5.0 * math.sin(4 * math.pi * (k * 1e-3 - t0) / period) for k in range(1500, 3501))
near("peak", p["peak_n_m"], peak, 1e-9)
near("after", p["after_n_m"], 3.0, 1e-9)
near("centre of mass shift", m["com_shift_mm"][0], -2.0, 1e-9)
near("shift onset in roll periods", m["shift"]["onset_periods"], 0.75, 1e-12)
near("shift onset angle", m["shift"]["onset_deg"], -12.0, 0)
near("steeper side of the surface", m["steepest_surface_deg"], 24.5, 0)


def seeds(*onsets):
    return [{"shift": {"onset_deg": o}} for o in onsets]


T = roll_study.DESIGN_PERIOD_S
# 15 deg has its onsets in 2 of 3 seeds, but 20 deg only in 1: the onset is 25, from where on they stay.
rows = [(10, T, None, seeds(None, None, None)), (15, T, None, seeds(5.0, None, 7.0)), (20, T, None, seeds(None, 9.0, None)),
        (25, T, None, seeds(11.0, None, 12.0)), (30, T, None, seeds(10.0, 12.0, 13.0)), (15, 8.0, None, seeds(None, None, None))]
if roll_study.shift_onset_amplitude(rows) != 25:
    fails.append(f"shift onset amplitude: {roll_study.shift_onset_amplitude(rows)} (want 25)")
if roll_study.shift_onset_amplitude(rows[:3]) is not None:  # 25 and 30 left out: 20 deg ends the plan without onsets
    fails.append("shift onset amplitude of a plan that ends without a shift: not None")
a = roll_study.aggregate([m, m])
near("aggregate mean", a["plates"]["bottom"]["amplitude_1_n_m"][0], p["amplitude_1_n_m"], 1e-12)
near("aggregate SE of equal runs", a["plates"]["bottom"]["amplitude_1_n_m"][1], 0.0, 1e-12)
u = roll_study.unwrap_about_mean([-170.0, 170.0, 178.0])
near("lags across 180 deg", sum(u) / 3, 179.333333333333, 1e-9)
for f in fails:
    print("FAIL", f)
print(f"roll_study analysis: {len(fails)} failures")
sys.exit(1 if fails else 0)
