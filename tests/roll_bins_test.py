"""tools/roll_bins.py's analysis on made-up run folders with known answers: two seeds of one
plate of four bins, the top one above the cargo's surface (rule 0: left out), the second flat in
seed 1 (no phase: no swing, and its lag from seed 2 alone); the DEM's change at the roll's crest is amplitude x cos(lag), and
the seeds' means and standard errors, lags averaged about their circular mean (170 and -170
give 180); then the cargo's centre of mass and surface angle over time."""
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import roll_bins  # noqa: E402

work = sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
fails = []


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fails.append(f"{what}: {got} (want {want} +- {tol})")


def fake_run(name, amp, lag, rule):
    d = os.path.join(work, name)
    os.makedirs(d)
    with open(os.path.join(d, "walls.csv"), "w") as f:
        f.write("wall,bin,centre_m,normal_pa,shear_pa,contacts,window_s\n")
        for k in range(4):
            f.write(f"hopper_port,{k},{0.005 + 0.01 * k},1,0,1,0.1\n")
        f.write("inner_bottom,0,0.005,1,0,1,0.1\n")
    bins = {"mean_pa": [500.0, 400.0, 300.0, 0.0], "amplitude_1_pa": amp, "lag_deg": lag}
    walls = [{"name": "hopper_port", "history": {"bins": bins}, "rule": {"roll_pa": rule}},
             {"name": "inner_bottom", "history": {"bins": bins}, "rule": {"roll_pa": rule}}]
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"results": {"walls": walls}}, f)
    return d


runs = [fake_run("s1", [100.0, 0.0, 40.0, 0.0], [170.0, None, 60.0, None], [-80.0, 50.0, 30.0, 0.0]),
        fake_run("s2", [120.0, 30.0, 60.0, 0.0], [-170.0, 0.0, 60.0, None], [-90.0, 50.0, 34.0, 0.0])]
per_run = [roll_bins.run_bins(d, ["hopper_port"]) for d in runs]
if list(per_run[0]) != ["hopper_port"]:
    fails.append(f"plates read: {list(per_run[0])} (want only hopper_port)")
if [r["bin"] for r in per_run[0]["hopper_port"]] != [0, 1, 2]:
    fails.append(f"bins kept: {[r['bin'] for r in per_run[0]['hopper_port']]} (want 0, 1 and 2)")
b0 = per_run[0]["hopper_port"][0]
near("crest, bin 0 seed 1", b0["crest_pa"], 100.0 * math.cos(math.radians(170)), 1e-9)
near("centre, bin 0", b0["centre_m"], 0.005, 1e-12)
near("length, bin 2", per_run[0]["hopper_port"][2]["length_m"], 0.01, 1e-12)
agg = roll_bins.aggregate(per_run)["hopper_port"]
a0, a1, a2 = agg
near("flat bin's crest", per_run[0]["hopper_port"][1]["crest_pa"], 0.0, 0)
near("flat in one seed: swing", a1["crest_pa"][0], 15.0, 1e-9)
near("its lag from the other seed", a1["lag_deg"][0], 0.0, 1e-9)
near("its lag seeds", a1["lag_seeds"], 1, 0)
near("amplitude mean", a0["amplitude_1_pa"][0], 110.0, 1e-9)
near("amplitude SE", a0["amplitude_1_pa"][1], 10.0, 1e-9)  # SD 14.14 / sqrt 2
near("lag about the circular mean", abs(a0["lag_deg"][0]), 180.0, 1e-9)
near("lag SE", a0["lag_deg"][1], 10.0, 1e-9)
near("crest mean", a0["crest_pa"][0], 0.5 * (100.0 + 120.0) * math.cos(math.radians(170)), 1e-9)
near("rule mean", a2["rule_pa"][0], 32.0, 1e-9)
near("crest, bin 2", a2["crest_pa"][0], 50.0 * 0.5, 1e-9)
near("seeds", a2["seeds"], 2, 0)
# Per seed: crest sums over rule sums, seed 1 (100 cos 170 + 0 + 20) / (-80 + 50 + 30) has a zero
# rule sum; so a plate of bins 0 and 2 only.
two = [{"hopper_port": [r for r in run["hopper_port"] if r["bin"] != 1]} for run in per_run]
ratio = roll_bins.plate_ratios(two)["hopper_port"]
want = [(100 * math.cos(math.radians(170)) + 20) / (-80 + 30), (120 * math.cos(math.radians(170)) + 30) / (-90 + 34)]
near("plate ratio", ratio[0], sum(want) / 2, 1e-9)
near("its SE", ratio[1], abs(want[0] - want[1]) / 2, 1e-9)
roll_bins.write_report(work, {"hopper_port": agg}, 2, 15, 15.64, os.path.join(sys.argv[1], "scenarios/hold/model_hold.toml"))
if "| 2 | 25 |" not in open(os.path.join(work, "roll_bins.md")).read():
    fails.append("roll_bins.md lacks bin 2's row at 25 mm")
# The cargo over time: from t0 = 1 s (ramp 0.5 s, duration 3 s, period 0.5 s) the centre of mass
# swings 0.5 mm across over the full-amplitude window and ends 0.2 mm to port; the surface turns 1 deg.
d = os.path.join(work, "cargo")
os.makedirs(d)
with open(os.path.join(d, "series.csv"), "w") as f:
    f.write("t_s,cargo_x_m,surface_angle_deg\n")
    for k in range(0, 4501):
        t = k * 1e-3
        u = t - 1.0
        x = 0.1 if u < 0 else 0.1 + 0.0005 * math.sin(2 * math.pi * u / 0.5) - (0.0002 if t > 4.0 else 0.0)
        a = 3.0 + (1.0 if t > 4.0 else 0.0)
        f.write(f"{t},{x},{a}\n")
with open(os.path.join(d, "summary.json"), "w") as f:
    json.dump({"scenario": {"motion": {"ramp_s": 0.5, "duration_s": 3.0}}, "timings": {"events_start_s": 1.0},
               "results": {"pressure_history": {"period_s": 0.5}}}, f)
c = roll_bins.run_cargo(d)
near("centre of mass swing", c["com_swing_mm"], 0.5, 1e-6)
near("centre of mass at the end", c["com_end_mm"], -0.2, 1e-9)
near("surface angle at the end", c["angle_end_deg"], 1.0, 1e-12)
near("surface angle swing", c["angle_swing_deg"], 0.0, 1e-12)
near("time in periods", c["periods"][-1], 7.0, 1e-9)

if fails:
    print("\n".join(fails))
    sys.exit(1)
print("roll_bins: all checks passed")
