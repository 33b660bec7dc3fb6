#!/usr/bin/env python3
"""Bin by bin along the plates of a rolling hold: the DEM pressure's swing beside the class rule's
inertial pressure, and the pictures at the extremes of the roll (issue 10's per-bin outputs).

Runs one (amplitude, period) point of tools/roll_study.py (the model hold at 1:100 rolling in the
hold frame about the rule's roll axis; full-scale period) for --seeds seeds with `orehold sweep`,
with pictures, and reads each run's summary.json: per bin of each plate, the history over the
full-amplitude window (the first harmonic's amplitude and its lag behind the roll, the mean) and
the rule's inertial pressure P_BD at the bin (`rule.roll_pa`: the load case of the largest roll to
port, on the packing at the end of the run). The DEM's change at that instant of the cycle is the
first harmonic at the roll's crest, amplitude x cos(lag), signed as the rule's is (positive: the
plate pressed harder). Means carry their standard error over the seeds; bins above the cargo's
surface (where the rule gives 0) are left out; a bin that no particle touched over the window
counts with no swing (amplitude and crest 0) and no lag. Writes DIR/roll_bins.md,
DIR/roll_bins.json, the seed-1 pictures at the two extremes, and, where matplotlib is installed,
DIR/fig_roll_bins.png. Also the cargo's centre of mass and surface angle in the hold's axes over
time (series.csv), their swing over the window and what is left at the end, and DIR/fig_roll_cargo.png.

  tools/roll_bins.py [--out DIR] [--amplitude DEG] [--period S] [--seeds N] [--jobs N] [--scenario FILE] [--analyse-only]
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import roll_study  # noqa: E402

ROOT = roll_study.ROOT
SIDES = ["hopper_port", "hopper_stbd", "side_port", "side_stbd"]


def bin_centres(run_dir):
    """{wall: [bin centre along the wall, m]} from walls.csv."""
    out = {}
    with open(os.path.join(run_dir, "walls.csv")) as f:
        for r in csv.DictReader(f):
            out.setdefault(r["wall"], []).append(float(r["centre_m"]))
    return out


def run_bins(run_dir, plates):
    """Per plate, per bin below the surface: centre, DEM mean, first-harmonic amplitude and lag,
    the signed change at the roll's crest, and the rule's P_BD."""
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    centres = bin_centres(run_dir)
    out = {}
    for w in summary["results"]["walls"]:
        if w["name"] not in plates:
            continue
        h, rule = w["history"]["bins"], w["rule"]
        rows = []
        edge = 0.0  # bins' edges from their centres, each mid-bin (the last bin may be shorter)
        for k, c in enumerate(centres[w["name"]]):
            length, edge = 2 * (c - edge), 2 * c - edge
            if rule["roll_pa"][k] == 0:
                continue
            # A bin no particle touched in the window is flat: no swing, no phase (lag None).
            amp, lag = h["amplitude_1_pa"][k], h["lag_deg"][k]
            crest = 0.0 if lag is None else amp * math.cos(math.radians(lag))
            rows.append({"bin": k, "centre_m": c, "length_m": length, "mean_pa": h["mean_pa"][k], "amplitude_1_pa": amp, "lag_deg": lag,
                         "crest_pa": crest, "rule_pa": rule["roll_pa"][k]})
        out[w["name"]] = rows
    return out


def run_cargo(run_dir):
    """The cargo in the hold's axes over the run (series.csv): the change of its centre of mass
    across (mm) and of its surface angle (deg) from the motion's start, against time in roll
    periods; their largest swing over the full-amplitude window, and what is left at the end."""
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    series = roll_study.read_series(os.path.join(run_dir, "series.csv"))
    motion = summary["scenario"]["motion"]
    t0, ramp, duration = summary["timings"]["events_start_s"], motion["ramp_s"], motion["duration_s"]
    period = summary["results"]["pressure_history"]["period_s"]
    start = min(range(len(series["t_s"])), key=lambda k: abs(series["t_s"][k] - t0))
    x0, a0 = series["cargo_x_m"][start], series["surface_angle_deg"][start]
    rows = [(t, 1e3 * (x - x0), a - a0) for t, x, a in zip(series["t_s"], series["cargo_x_m"], series["surface_angle_deg"])
            if t >= t0]
    window = [r for r in rows if t0 + ramp <= r[0] <= t0 + duration - ramp]
    return {"periods": [(r[0] - t0) / period for r in rows], "com_mm": [r[1] for r in rows], "angle_deg": [r[2] for r in rows],
            "com_swing_mm": 0.5 * (max(r[1] for r in window) - min(r[1] for r in window)),
            "angle_swing_deg": 0.5 * (max(r[2] for r in window) - min(r[2] for r in window)),
            "com_end_mm": rows[-1][1], "angle_end_deg": rows[-1][2]}


def aggregate(per_run):
    """Per plate and bin (bins below the surface in every seed): mean and SE over the seeds of
    each quantity, a flat bin's swing counted as 0; the lag over the seeds whose bin has one."""
    out = {}
    for plate in per_run[0]:
        common = set.intersection(*[{r["bin"] for r in run[plate]} for run in per_run])
        rows = []
        for k in sorted(common):
            vals = [next(r for r in run[plate] if r["bin"] == k) for run in per_run]
            row = {"bin": k, "centre_m": vals[0]["centre_m"], "seeds": len(vals)}
            for key in ("mean_pa", "amplitude_1_pa", "crest_pa", "rule_pa"):
                row[key] = roll_study.mean_se([v[key] for v in vals])
            lags = [v["lag_deg"] for v in vals if v["lag_deg"] is not None]
            row["lag_seeds"] = len(lags)
            row["lag_deg"] = roll_study.mean_se(roll_study.unwrap_about_mean(lags)) if lags else (float("nan"), float("nan"))
            rows.append(row)
        out[plate] = rows
    return out


def ms(pair, digits=0):
    m, se = pair
    return f"{m:.{digits}f} ± {se:.{digits}f}" if math.isfinite(se) else f"{m:.{digits}f}"


def plate_ratios(per_run):
    """Per plate: the DEM's change at the crest integrated over the plate's bins below the surface
    over the rule's P_BD integrated likewise (the forces' ratio), mean and SE over the seeds."""
    def force(run, plate, key):
        return sum(r[key] * r["length_m"] for r in run[plate])
    return {plate: roll_study.mean_se([force(run, plate, "crest_pa") / force(run, plate, "rule_pa") for run in per_run])
            for plate in per_run[0]}


def cargo_summary(cargo):
    return {k: roll_study.mean_se([c[k] for c in cargo]) for k in ("com_swing_mm", "angle_swing_deg", "com_end_mm", "angle_end_deg")}


def write_report(out_dir, agg, seeds, amplitude, period, base, cargo=None, ratios=None):
    lines = [f"# Pressure bin by bin in a rolling hold: {amplitude:g} deg at {period:g} s (full scale)", "",
             f"Written by `tools/roll_bins.py` from {seeds} seeds of `{os.path.relpath(base, ROOT)}` rolling in the hold "
             "frame about the rule's roll axis (tools/roll_study.py's point). Per bin below the cargo's surface, mean ± SE "
             "over the seeds: the DEM's mean pressure over the full-amplitude window, its first harmonic at the roll's "
             "period (amplitude, lag behind the roll: 0 in phase, 180 in opposition), the DEM's change at the roll's crest "
             "to port (amplitude x cos(lag)), and the class rule's inertial pressure P_BD for that roll (IACS CSR Pt 1 "
             "Ch 4 Sec 6 [2], the load case of summary.json's `rule.roll_load_case`, f_b = 1), with their ratio. "
             "Position: along the plate from its first point (scenarios/README.md, plate table of `orehold check`).", ""]
    if ratios:
        lines += ["Over each plate's bins below the surface, the DEM's change at the crest over the rule's P_BD (mean ± SE "
                  "over the seeds): " + ", ".join(f"{p} {ms(r, 2)}" for p, r in ratios.items()) + ".", ""]
    for plate, rows in agg.items():
        lines += [f"## {plate}", "", "| bin | at (mm) | DEM mean (Pa) | DEM amplitude (Pa) | lag (deg) | DEM at crest (Pa) | rule P_BD (Pa) | DEM / rule |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in rows:
            ratio = r["crest_pa"][0] / r["rule_pa"][0] if r["rule_pa"][0] else float("nan")
            lag = ms(r["lag_deg"]) if r["lag_seeds"] else "none"
            if 0 < r["lag_seeds"] < r["seeds"]:
                lag += f" ({r['lag_seeds']} seeds)"
            lines.append(f"| {r['bin']} | {1e3 * r['centre_m']:.0f} | {ms(r['mean_pa'])} | {ms(r['amplitude_1_pa'])} | "
                         f"{lag} | {ms(r['crest_pa'])} | {ms(r['rule_pa'])} | {ratio:.2f} |")
        lines.append("")
    if cargo:
        c = cargo_summary(cargo)
        lines += ["## The cargo in the hold's axes", "",
                  "series.csv's `cargo_x_m` and `surface_angle_deg` (a line through the whole surface profile, > 0 rising to "
                  "starboard), as changes from the motion's start, mean ± SE over the seeds:", "",
                  "| | over the full-amplitude window, half range | at the end of the run |", "| --- | --- | --- |",
                  f"| centre of mass across (mm) | {ms(c['com_swing_mm'], 2)} | {ms(c['com_end_mm'], 2)} |",
                  f"| surface angle (deg) | {ms(c['angle_swing_deg'], 2)} | {ms(c['angle_end_deg'], 2)} |", "",
                  "Figure: `fig_roll_cargo.png` (each seed against time in roll periods).", ""]
    lines += ["Pictures (seed 1): `fig_roll_port_down.png`, `fig_roll_starboard_down.png` (the hold at the largest roll each "
              "way, with a bar per bin outside each plate as long as the bin's mean pressure over one series interval); "
              "the bins above as `fig_roll_bins.png`.", ""]
    with open(os.path.join(out_dir, "roll_bins.md"), "w") as f:
        f.write("\n".join(lines))


def figure(out_dir, agg):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, len(agg), figsize=(4 * len(agg), 3.6), squeeze=False)
    for ax, (plate, rows) in zip(axes[0], agg.items()):
        x = [1e3 * r["centre_m"] for r in rows]
        ax.errorbar(x, [r["crest_pa"][0] for r in rows], yerr=[r["crest_pa"][1] for r in rows], fmt="o-", ms=3,
                    capsize=2, label="DEM at the crest")
        ax.errorbar(x, [r["amplitude_1_pa"][0] for r in rows], yerr=[r["amplitude_1_pa"][1] for r in rows], fmt=".:",
                    capsize=2, label="DEM amplitude")
        ax.plot(x, [r["rule_pa"][0] for r in rows], "k--", label="rule P_BD")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_title(plate)
        ax.set_xlabel("along the plate (mm)")
    axes[0][0].set_ylabel("pressure (Pa)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "fig_roll_bins.png"), dpi=110)


def cargo_figure(out_dir, cargo):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
    for k, c in enumerate(cargo):
        axes[0].plot(c["periods"], c["com_mm"], lw=0.8, label=f"seed {k + 1}")
        axes[1].plot(c["periods"], c["angle_deg"], lw=0.8)
    axes[0].set_ylabel("centre of mass across (mm)")
    axes[1].set_ylabel("surface angle to the hold (deg)")
    for ax in axes:
        ax.set_xlabel("time from the motion's start (roll periods)")
        ax.axhline(0, color="0.7", lw=0.5)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "fig_roll_cargo.png"), dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "roll_bins"))
    ap.add_argument("--amplitude", type=float, default=15.0, help="roll amplitude, deg")
    ap.add_argument("--period", type=float, default=roll_study.DESIGN_PERIOD_S, help="full-scale roll period, s")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "hold", "model_hold.toml"))
    ap.add_argument("--orehold", default=os.path.join(ROOT, "build", "orehold"))
    ap.add_argument("--scale", type=float, default=roll_study.MODEL_SCALE)
    ap.add_argument("--analyse-only", action="store_true", help="read the runs already in --out")
    a = ap.parse_args()
    base = os.path.abspath(a.scenario)
    os.makedirs(a.out, exist_ok=True)
    name = roll_study.point_name(a.amplitude, a.period)
    toml = os.path.join(a.out, name + ".toml")
    with open(toml, "w") as f:
        f.write(roll_study.point_toml(base, a.amplitude, a.period, a.scale, pictures=True))
    done = roll_study.sweep_runs(a.orehold, toml, os.path.join(a.out, name), a.seeds, a.jobs, a.analyse_only)
    per_run = [run_bins(d, SIDES) for d in done]
    agg = aggregate(per_run)
    for picture in ("roll_port_down.png", "roll_starboard_down.png"):
        src = os.path.join(done[0], "pictures", picture)
        if os.path.exists(src):
            shutil.copy(src, os.path.join(a.out, "fig_" + picture))
    cargo = [run_cargo(d) for d in done]
    ratios = plate_ratios(per_run)
    write_report(a.out, agg, len(done), a.amplitude, a.period, base, cargo, ratios)
    figure(a.out, agg)
    cargo_figure(a.out, cargo)
    with open(os.path.join(a.out, "roll_bins.json"), "w") as f:
        json.dump({"amplitude_deg": a.amplitude, "period_s": a.period, "seeds": len(done), "plates": agg,
                   "plate_ratios": ratios, "cargo": cargo_summary(cargo)}, f, indent=1)
    print(f"{a.out}/roll_bins.md")


if __name__ == "__main__":
    main()
