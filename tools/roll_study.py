#!/usr/bin/env python3
"""The plates' load in a rolling hold against roll amplitude and period (issue 10's study).

For every (amplitude, period) point it writes a scenario that takes SCENARIO (default the model
hold at 1:100) as its base and adds a harmonic roll in the hold frame about the rule's roll axis
(Froude-scaled: the periods are full scale), runs it for --seeds seeds with `orehold sweep` (which
skips finished runs, so an interrupted study continues), and reads each run's series.csv: per
plate, the normal force before the roll (static), and over the periods at full amplitude (after
the fade-in, before the fade-out) a fit of its mean, creep and the roll's first two harmonics
(amplitudes, the first's lag behind the roll) and its peak; after the roll, the change left in the
plate's force and in the cargo's centre of mass; and the shift detector's onset of bulk sliding
(scenarios/README.md, "Cargo shift": 10 % of the mass displaced half a median diameter relative
to the hold, for 0.2 s). Means carry their standard error over the seeds. Writes
DIR/roll_study.md, DIR/roll_study.json and, where matplotlib is installed, DIR/fig_roll_study.png.

The shift-onset amplitude (the rule, fixed on 2026-12-15 before the 25 and 30 deg points first
ran): the smallest amplitude at the design period at which the detector finds an onset in at
least half of the seeds, as it does at every larger amplitude of the plan; none when no amplitude
qualifies (the onset lies above the plan).

  tools/roll_study.py [--out DIR] [--seeds N] [--jobs N] [--scenario FILE] [--quick] [--analyse-only]
"""
import argparse
import csv
import json
import math
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL_SCALE = 0.01       # the model hold is 1:100 (--scale 1 for the full-scale section)
ROLL_AXIS_M = 12.35      # full scale: R = min(D/4 + T_LC/2, D/2) above the base line (D 24.7 m, T_LC 18.1 m)
DESIGN_PERIOD_S = 15.64  # the CSR design roll period of this Capesize (scenarios/motion/design_roll.toml)
FULL = {"amplitudes_deg": [5, 10, 15, 20, 25, 30], "periods_s": [8.0, 10.0, 20.0], "at_deg": 15}
QUICK = {"amplitudes_deg": [10, 20], "periods_s": [], "at_deg": 20}


def plan(points):
    """(amplitude deg, full-scale period s): the amplitudes at the design period, then the other
    periods at one amplitude."""
    out = [(a, DESIGN_PERIOD_S) for a in points["amplitudes_deg"]]
    out += [(points["at_deg"], t) for t in points["periods_s"]]
    return out


def point_name(amplitude_deg, period_s):
    return f"roll_{amplitude_deg:g}deg_{period_s:g}s"


def point_toml(base, amplitude_deg, period_s, scale, rule_only=False, pictures=False):
    """rule_only: the roll cut to 1 ms (a fade in and out of 0.5 ms), so that the run ends on the
    settled packing and its summary carries the class rule's inertial pressure for this roll;
    pictures: output.pictures (the hold at the roll's extremes)."""
    cut = 'ramp = "0.5 ms"\nduration = "1 ms"\n' if rule_only else ""
    shift = "" if rule_only else "\n[shift]\ndetect = true\n"
    return f"""# Written by tools/roll_study.py: {base} rolling {amplitude_deg:g} deg at {period_s:g} s (full scale).
base = "{base}"
title = "Hold at scale {scale:g} rolling {amplitude_deg:g} deg at {period_s:g} s (full scale)"

[motion]
frame = "hold"
scale = {scale}
centre = ["0 m", "{ROLL_AXIS_M * scale:g} m"]
{cut}[[motion.roll]]
amplitude = "{amplitude_deg:g} deg"
period = "{period_s:g} s"

{shift}
[output]
series_every = "0.005 s"
vtk = false
pictures = {"true" if pictures else "false"}
frame_every = "0 s"
"""


def plates(orehold, scenario):
    """{plate: (a, b)} from the plate table `orehold check` prints."""
    out = subprocess.run([orehold, "check", scenario], capture_output=True, text=True, check=True).stdout
    rows = re.findall(r"^\s+(\w+)\s+[-\d.]+\s+[-\d.e]+\s+\(([-\d.e]+), ([-\d.e]+)\) -> \(([-\d.e]+), ([-\d.e]+)\)$", out, re.M)
    return {r[0]: ((float(r[1]), float(r[2])), (float(r[3]), float(r[4]))) for r in rows}


def inward_normals(plate_ends):
    """Unit normal of each plate pointing into the hold (towards the centroid of the plates' ends;
    the section is convex)."""
    pts = [p for ends in plate_ends.values() for p in ends]
    cx, cy = sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)
    out = {}
    for name, ((ax, ay), (bx, by)) in plate_ends.items():
        tx, ty = bx - ax, by - ay
        n = math.hypot(tx, ty)
        nx, ny = -ty / n, tx / n
        if (cx - ax) * nx + (cy - ay) * ny < 0:
            nx, ny = -nx, -ny
        out[name] = (nx, ny)
    return out


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def plate_load(series, normal):
    """The plate's normal force (N/m, pressing outwards positive) at each sample: the force the
    cargo puts on the wall is along minus the inward normal."""
    nx, ny = normal
    return lambda name: [-(fx * nx + fy * ny) for fx, fy in zip(series[name + "_fx_n_m"], series[name + "_fy_n_m"])]


def window_fit(t, f, t0, t1, period):
    """Over t0 <= t <= t1: the least-squares fit f = a + b (t - t0) + sum_k c_k sin(k w (t - t0) - phi_k),
    k = 1, 2, w = 2 pi / period (the roll's frequency and its double: a symmetric plate such as
    the inner bottom answers at twice the roll's frequency; the linear term takes the packing's
    slow creep out). Returns the mean a + b (t1 - t0) / 2, the first and second harmonic's
    amplitudes c_1, c_2, the first's phase lag phi_1 behind the roll (deg; the roll is
    sin(w (t - t0)) once faded in) and the largest value."""
    import numpy as np
    sel = [(s - t0, x) for s, x in zip(t, f) if t0 <= s <= t1]
    if len(sel) < 8:
        raise ValueError(f"{len(sel)} samples in [{t0}, {t1}]: too few to fit")
    tt, y = np.array([s for s, _ in sel]), np.array([x for _, x in sel])
    w = 2 * math.pi / period
    cols = [np.ones_like(tt), tt]
    for k in (1, 2):
        cols += [np.sin(k * w * tt), np.cos(k * w * tt)]
    c = np.linalg.lstsq(np.stack(cols, axis=1), y, rcond=None)[0]
    # c_k sin(k w t - phi) = c_k cos(phi) sin(k w t) - c_k sin(phi) cos(k w t)
    c = [float(x) for x in c]
    return {"mean": c[0] + c[1] * 0.5 * float(tt[-1] + tt[0]), "amplitude_1": math.hypot(c[2], c[3]),
            "amplitude_2": math.hypot(c[4], c[5]), "lag_deg": math.degrees(math.atan2(-c[3], c[2])),
            "peak": float(y.max())}


def run_measures(run_dir, normals, period_model_s):
    """Per plate: static, the full-amplitude window's mean / amplitude / peak, the change left after
    the roll; the centre of mass's shift."""
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    series = read_series(os.path.join(run_dir, "series.csv"))
    t = series["t_s"]
    t0 = summary["timings"]["events_start_s"]
    motion = summary["scenario"]["motion"]
    ramp, duration = motion["ramp_s"], motion["duration_s"]
    walls = {w["name"]: w for w in summary["results"]["walls"]}
    out = {"plates": {}}
    for name, n in normals.items():
        f = plate_load(series, n)(name)
        static = statistics.fmean([x for s, x in zip(t, f) if t0 - 0.1 <= s <= t0])
        # The full-amplitude periods: after the fade-in, before the fade-out; whole periods from
        # t0 + ramp, so the roll there is sin(w (t - t0)) with the phase the fit refers to.
        full = window_fit(t, f, t0 + ramp, t0 + duration - ramp, period_model_s)
        out["plates"][name] = {"static_n_m": static, "mean_n_m": full["mean"], "amplitude_1_n_m": full["amplitude_1"],
                               "amplitude_2_n_m": full["amplitude_2"], "lag_deg": full["lag_deg"],
                               "peak_n_m": full["peak"], "after_n_m": walls[name]["normal_force_n_m"] - static}
    cargo = summary["results"]["cargo"]
    (x0, y0), (x1, y1) = cargo["after_fill"]["centre_of_mass_m"], cargo["final"]["centre_of_mass_m"]
    out["com_shift_mm"] = [1e3 * (x1 - x0), 1e3 * (y1 - y0)]
    # The steeper side of the surface the fill left: with the roll, what the repose angle is up against.
    sides = [cargo["after_fill"].get(k) for k in ("angle_left_deg", "angle_right_deg")]
    out["steepest_surface_deg"] = max(sides) if None not in sides else float("nan")
    onset_s = summary["results"].get("shift_onset_s")
    out["shift"] = {"onset_deg": summary["results"].get("shift_onset_deg"),
                    "onset_periods": None if onset_s is None else (onset_s - t0) / period_model_s,
                    "moved_fraction": summary["results"].get("shift_moved_fraction")}
    out["period_model_s"] = period_model_s
    out["particles"] = summary["results"]["particles"]
    out["wall_s"] = summary["timings"]["wall_seconds"]
    return out


def rule_measures(run_dir):
    """Per plate: the class rule's static force and its inertial force for the run's roll (its
    largest roll to port), integrated over the plate (summary.json's walls[].rule)."""
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    return {w["name"]: {"rule_static_n_m": w["rule"]["rule_force_n_m"], "rule_roll_n_m": w["rule"]["roll_force_n_m"]}
            for w in summary["results"]["walls"] if "rule" in w}


def sweep_runs(orehold, toml, runs, seeds, jobs, analyse_only):
    """The finished run folders of `orehold sweep` on toml (run first unless analyse_only)."""
    if not analyse_only:
        # Exit 5: a run missed one of the base scenario's [[expect]] (its static values), which a
        # roll may well do; the run itself finished.
        rc = subprocess.run([orehold, "sweep", toml, "--seeds", str(seeds), "--jobs", str(jobs), "--out", runs]).returncode
        if rc not in (0, 5):
            sys.exit(f"{toml}: orehold sweep failed ({rc})")
    sweep = json.load(open(os.path.join(runs, "sweep.json")))
    done = [os.path.join(runs, r["dir"]) for r in sweep["runs"] if r["exit_code"] in (0, 5)]
    if not done:
        sys.exit(f"{runs}: no finished run")
    return done


def mean_se(values):
    m = statistics.fmean(values)
    return m, (statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else float("nan"))


def unwrap_about_mean(angles_deg):
    """Angles turned by whole turns to lie within 180 deg of their circular mean, so that -170 and
    170 average to 180, not 0."""
    c = math.degrees(math.atan2(sum(math.sin(math.radians(a)) for a in angles_deg),
                                sum(math.cos(math.radians(a)) for a in angles_deg)))
    return [c + ((a - c + 180.0) % 360.0 - 180.0) for a in angles_deg]


def fmt_mse(values, digits=0):
    if not all(math.isfinite(v) for v in values):
        return "-"
    if len(values) == 1:  # one seed: no standard error to give
        return f"{values[0]:.{digits}f}"
    m, se = mean_se(values)
    return f"{m:.{digits}f} +- {se:.{digits}f}"


def aggregate(per_run):
    """Per plate and measure: mean and SE over the runs."""
    out = {"seeds": len(per_run), "plates": {}}
    for name in per_run[0]["plates"]:
        out["plates"][name] = {k: mean_se([r["plates"][name][k] for r in per_run]) for k in per_run[0]["plates"][name]}
    out["com_shift_x_mm"] = mean_se([r["com_shift_mm"][0] for r in per_run])
    return out


def shift_onset_amplitude(rows):
    """The rule of the module's docstring: rows are (amplitude deg, period s, aggregate, per_run);
    returns the onset amplitude at the design period, or None."""
    found = sorted((a, 2 * sum(r["shift"]["onset_deg"] is not None for r in per_run) >= len(per_run))
                   for a, t, _, per_run in rows if t == DESIGN_PERIOD_S)
    onset = None
    for a, shifted in reversed(found):
        if not shifted:
            break
        onset = a
    return onset


PLATES = ["inner_bottom", "hopper_port", "hopper_stbd", "side_port", "side_stbd", "topside_port", "topside_stbd"]


def write_report(out_dir, rows, seeds, base, scale):
    lines = [
        "# Plate loads in a rolling hold",
        "",
        f"Written by `tools/roll_study.py` from the runs under `{os.path.relpath(out_dir, ROOT)}`. Base scenario: `{os.path.relpath(base, ROOT)}` "
        f"(a Capesize hold section at scale {scale:g}, {rows[0][3][0]['particles']} discs). Roll in the hold frame about the rule's roll axis "
        f"({ROLL_AXIS_M:g} m above the base line at full scale), Froude-scaled: periods below are full scale "
        f"(at this scale x {math.sqrt(scale):g}). Each run fades the roll in over one period, rolls three periods at full "
        f"amplitude and fades it out over one. "
        + (f"Every number is the mean +- standard error over {seeds} seeds (seeds 1 to {seeds})" if seeds > 1 else
           "One seed (seed 1): single values, no standard error")
        + "; forces are normal forces on the plate, N per metre of hold length at this scale; "
        f"wall time: {fmt_mse([r['wall_s'] for row in rows for r in row[3]])} s per run.",
        "",
        "- static: the plate's normal force over the 0.1 s before the roll; during the roll, over the three "
        "full-amplitude periods, a least-squares fit of mean + creep + the roll's first and second harmonics: "
        "mean, amplitude 1 (at the roll's frequency), lag (of that harmonic behind the roll, deg: about 0 for a plate "
        "the cargo leans on when the hold rolls to port, 180 for its starboard twin), ratio (amplitude 1 / static), "
        "amplitude 2 (at twice the frequency: the inner bottom's answer to a symmetric roll), peak (the largest "
        "sample); after: the force left changed once the hold is back upright; COM: the cargo's centre of mass "
        "across the hold, final minus after filling (to port negative).",
        "",
    ]
    for name in PLATES:
        if name not in rows[0][2]["plates"]:
            continue
        lines += [f"## {name}", "",
                  "| roll (deg) | period (s) | static (N/m) | mean | amplitude 1 | lag (deg) | ratio | amplitude 2 | peak | after |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for a, t, agg, per_run in rows:
            p = [r["plates"][name] for r in per_run]
            ratio = [x["amplitude_1_n_m"] / x["static_n_m"] if x["static_n_m"] > 0 else float("nan") for x in p]
            lines.append(
                f"| {a:g} | {t:g} | {fmt_mse([x['static_n_m'] for x in p])} | {fmt_mse([x['mean_n_m'] for x in p])} | "
                f"{fmt_mse([x['amplitude_1_n_m'] for x in p], 1)} | {fmt_mse(unwrap_about_mean([x['lag_deg'] for x in p]))} | "
                f"{fmt_mse(ratio, 3)} | {fmt_mse([x['amplitude_2_n_m'] for x in p], 1)} | "
                f"{fmt_mse([x['peak_n_m'] for x in p])} | {fmt_mse([x['after_n_m'] for x in p], 1)} |")
        lines.append("")
    if "inner_bottom" in rows[0][2]["plates"]:
        # If the floor carries the cargo's weight component g cos(roll), roll = A sin(w t) makes
        # its load static (1 - A^2/4 + (A^2/4) cos(2 w t)) to order A^2: a second harmonic of
        # static A^2 / 4.
        lines += ["## The inner bottom against g cos(roll)", "",
                  "If the inner bottom carried the weight component g cos(roll), a roll A sin(w t) would give it a "
                  "second harmonic of static x A^2 / 4 (A in rad, to order A^2).", "",
                  "| roll (deg) | period (s) | amplitude 2 (N/m) | static x A^2 / 4 | ratio |", "| --- | --- | --- | --- | --- |"]
        for a, t, agg, per_run in rows:
            p = [r["plates"]["inner_bottom"] for r in per_run]
            q = [x["static_n_m"] * math.radians(a) ** 2 / 4 for x in p]
            lines.append(f"| {a:g} | {t:g} | {fmt_mse([x['amplitude_2_n_m'] for x in p], 1)} | {fmt_mse(q, 1)} | "
                         f"{fmt_mse([x['amplitude_2_n_m'] / y for x, y in zip(p, q)], 2)} |")
        lines.append("")
    with_rule = [row for row in rows if all("rule" in r for r in row[3])]
    if with_rule:
        lines += ["## Against the class rule's inertial pressure", "",
                  "The rule's dry-bulk inertial pressure f_b rho [0.25 a_Y (y_G - y) + f_dc K_C a_Z (z_C - z)] (f_b = "
                  "f_dc = 1) for each roll's load case: the largest roll to port with the angular acceleration "
                  "theta omega^2 back toward upright about the roll axis (a_Y = -(g sin theta + alpha (z - R)), a_Z "
                  "= alpha (y - y_R); the change g (1 - cos theta) of the vertical is not in the rule's a_Z), "
                  "integrated over the plate below its cargo surface; rho, K_C and z_C of the settled packing before "
                  "the roll (each seed's run cut to a 1 ms roll, `*_rule` folders). DEM: amplitude 1 of the plate's "
                  "normal force above; its sign: + where it is in phase with the roll to port. Rule static: rho g "
                  "K_C (z_C - z) integrated likewise, beside the DEM's static force.", "",
                  "| plate | roll (deg) | period (s) | DEM static | rule static | DEM amplitude 1 | rule inertial | DEM / rule |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for name in ("hopper_port", "hopper_stbd", "side_port", "side_stbd", "topside_port", "topside_stbd"):
            for a, t, agg, per_run in with_rule:
                # Plates the cargo does not reach (the topside tanks of this fill) are left out.
                if name not in per_run[0]["plates"] or name not in per_run[0]["rule"] or not any(
                        r["rule"][name]["rule_roll_n_m"] for r in per_run):
                    continue
                p = [r["plates"][name] for r in per_run]
                q = [r["rule"][name] for r in per_run]
                # In phase with the roll to port (lag within 90 deg of 0): +; in antiphase: -.
                dem = [x["amplitude_1_n_m"] * (1 if math.cos(math.radians(x["lag_deg"])) >= 0 else -1) for x in p]
                ratio = [d / y["rule_roll_n_m"] if y["rule_roll_n_m"] else float("nan") for d, y in zip(dem, q)]
                lines.append(f"| {name} | {a:g} | {t:g} | {fmt_mse([x['static_n_m'] for x in p])} | "
                             f"{fmt_mse([y['rule_static_n_m'] for y in q])} | {fmt_mse(dem, 1)} | "
                             f"{fmt_mse([y['rule_roll_n_m'] for y in q], 1)} | {fmt_mse(ratio, 2)} |")
        lines.append("")
    onset = shift_onset_amplitude(rows)
    lines += ["## Cargo shift", "",
              "The shift detector (scenarios/README.md, \"Cargo shift\") per run: onset, the roll angle at the first sample "
              "from which 10 % of the cargo's mass stays displaced more than half a median diameter relative to the hold for "
              "0.2 s, and its time in roll periods from the start of the fade-in (none: no onset); moved: that mass fraction "
              "at the end; steeper side: the larger of the two side angles of the cargo's surface after filling "
              "(summary.json's cargo.after_fill). Shift-onset amplitude (the smallest amplitude at the design period with an onset in at least half "
              "of the seeds, as at every larger one; rule fixed before the 25 and 30 deg points ran): "
              + (f"**{onset:g} deg**." if onset is not None else "none within the plan."), "",
              "| roll (deg) | period (s) | seeds with an onset | onset (deg), per seed | onset (periods) | moved at the end | "
              "COM shift across (mm) | steeper side of the surface after filling (deg) |",
              "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for a, t, agg, per_run in rows:
        sh = [r["shift"] for r in per_run]
        angles = ", ".join("none" if x["onset_deg"] is None else f"{x['onset_deg']:.1f}" for x in sh)
        periods = ", ".join("-" if x["onset_periods"] is None else f"{x['onset_periods']:.2f}" for x in sh)
        hits = sum(x["onset_deg"] is not None for x in sh)
        lines.append(f"| {a:g} | {t:g} | {hits} of {len(sh)} | {angles} | {periods} | "
                     f"{fmt_mse([x['moved_fraction'] for x in sh], 3)} | {fmt_mse([r['com_shift_mm'][0] for r in per_run], 2)} | "
                     f"{fmt_mse([r['steepest_surface_deg'] for r in per_run], 1)} |")
    lines.append("")
    if os.path.exists(os.path.join(out_dir, "fig_roll_study.png")):
        lines += ["![plate load amplitude](fig_roll_study.png)", ""]
    with open(os.path.join(out_dir, "roll_study.md"), "w") as f:
        f.write("\n".join(lines))


def figure(out_dir, rows):
    if len(rows) < 2:  # one point is a table, not a curve
        return
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is missing (Debian: python3-matplotlib): no figure", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    at_deg = max((r[0] for r in rows if r[1] != DESIGN_PERIOD_S), default=None)
    panels = ((axes[0], [r for r in rows if r[1] == DESIGN_PERIOD_S], 0),
              (axes[1], [r for r in rows if r[0] == at_deg], 1))
    for ax, sel, x in panels:
        for name, key in (("inner_bottom", "amplitude_2_n_m"), ("hopper_port", "amplitude_1_n_m"),
                          ("side_port", "amplitude_1_n_m"), ("topside_port", "amplitude_1_n_m")):
            pts = sorted((r[x], r[2]["plates"][name][key]) for r in sel)
            if pts:
                ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[p[1][1] if math.isfinite(p[1][1]) else 0.0 for p in pts], marker="o",
                            capsize=3, label=f"{name} ({'2nd' if key.startswith('amplitude_2') else '1st'} harmonic)")
    axes[0].set(xlabel="roll amplitude (deg), period 15.64 s", ylabel="normal force amplitude (N/m, model)")
    axes[1].set(xlabel=f"roll period, full scale (s), amplitude {at_deg} deg", ylabel="normal force amplitude (N/m, model)")
    for ax in axes:
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "fig_roll_study.png"), dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "roll_study"))
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "hold", "model_hold.toml"))
    ap.add_argument("--orehold", default=os.path.join(ROOT, "build", "orehold"))
    ap.add_argument("--quick", action="store_true", help="two amplitudes at the design period")
    ap.add_argument("--scale", type=float, default=MODEL_SCALE, help="the base scenario's scale (1: full scale)")
    ap.add_argument("--points", help="AMPLITUDE_DEG:PERIOD_S,... instead of the plan (full-scale periods)")
    ap.add_argument("--analyse-only", action="store_true", help="read the runs already in --out")
    a = ap.parse_args()
    base = os.path.abspath(a.scenario)
    os.makedirs(a.out, exist_ok=True)
    normals = inward_normals({k: v for k, v in plates(a.orehold, base).items() if k in PLATES})
    rows = []
    points = [tuple(float(x) for x in p.split(":")) for p in a.points.split(",")] if a.points else plan(QUICK if a.quick else FULL)
    for amp, period in points:
        name = point_name(amp, period)
        toml = os.path.join(a.out, name + ".toml")
        with open(toml, "w") as f:
            f.write(point_toml(base, amp, period, a.scale))
        runs = os.path.join(a.out, name)
        if a.analyse_only and not os.path.exists(os.path.join(runs, "sweep.json")):
            print(f"{name}: not run yet, left out")
            continue
        done = sweep_runs(a.orehold, toml, runs, a.seeds, a.jobs, a.analyse_only)
        rule_toml = os.path.join(a.out, name + "_rule.toml")
        with open(rule_toml, "w") as f:
            f.write(point_toml(base, amp, period, a.scale, rule_only=True))
        rule_runs = os.path.join(a.out, name + "_rule")
        rule = None
        if not a.analyse_only or os.path.exists(os.path.join(rule_runs, "sweep.json")):
            rule = [rule_measures(d) for d in sweep_runs(a.orehold, rule_toml, rule_runs, a.seeds, a.jobs, a.analyse_only)]
        per_run = [run_measures(d, normals, period * math.sqrt(a.scale)) for d in done]
        if rule:
            for r, q in zip(per_run, rule):
                r["rule"] = q
        rows.append((amp, period, aggregate(per_run), per_run))
        print(f"{name}: {len(done)} runs; hopper_port amplitude {fmt_mse([r['plates']['hopper_port']['amplitude_1_n_m'] for r in per_run], 1)} N/m")
    figure(a.out, rows)
    write_report(a.out, rows, min(len(r[3]) for r in rows), base, a.scale)
    with open(os.path.join(a.out, "roll_study.json"), "w") as f:
        json.dump([{"amplitude_deg": r[0], "period_s": r[1], "seeds": len(r[3]), "runs": r[3]} for r in rows], f, indent=1)
    print(f"{a.out}/roll_study.md")


if __name__ == "__main__":
    main()
