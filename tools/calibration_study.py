#!/usr/bin/python3
"""Calibration study of the paper's open choices (issue 9): which reading of the paper makes its
repose angles, and which becomes the default.

Three choices the paper leaves open decide its repose angles:
  - the cap rule above M_lim: `paper_reduced` or `paper_literal` (contact.rolling);
  - the slip reset: `spring` or `spring_dashpot` (contact.slip_reset);
  - the tangential stiffness ratio K_t/K_n (contact.stiffness_ratio): Mindlin's 2(1-nu)/(2-nu)
    (0.824 at nu = 0.3, today's default) or G/E = 1/(2(1+nu)) (0.385), the ratio that ties the
    shear spring to the shear modulus as the normal spring is tied to Young's modulus, the usual
    choice of the Japanese DEM literature the paper belongs to.

Phase `combos`: every combination (8) at friction 34 deg, M_lim 0.5 and 2.5 m g r,
scenarios/paper/repose.toml otherwise unchanged, seeds 1..N. Phase `fig5`: the Fig. 5 sweep
(friction 10, 15, 20, 25, 30, 34, 40, 45 deg, both caps) for the two best combinations.
Each phase is one `orehold sweep` (it skips finished runs: an interrupted study continues; a
larger --seeds adds seeds to every point).

THE RULE (fixed before the runs; the angle is results.surface_fit.angle_deg, the report's
column-top line):
  1. For each combination c: D_c = |mean(0.5) - 25| + |mean(2.5) - 35| deg (the paper's Fig. 4
     angles), SE_c = sqrt(SE(0.5)^2 + SE(2.5)^2), means and SEs over the seeds.
  2. Rank by D. The best b; a combination c ties with b when D_c - D_b < 2 sqrt(SE_b^2 + SE_c^2).
  3. Without ties, b wins. With ties, among the tied: the one whose Fig. 5 slope (mean of the two
     caps' weighted-fit slopes) is closest to the paper's 0.29 deg/deg (25 -> 35 deg over
     10 -> 45 deg) wins, once the fig5 phase has run for them; until then the decision is
     "undecided" and today's default stays if it is in the tie, else b.
Phase `sensitivity` (after the decision; it changes nothing in it): the winner, one factor
changed at a time, both caps, 8 seeds each: the fill released at once (particles.fill =
"lattice") instead of poured in 3 layers, and the tangential dashpot at 0.3 of critical instead
of 1. A factor moves a cap's angle when |mean(changed) - mean(as is)| exceeds 2 SEs of the
difference, sqrt(SE_1^2 + SE_2^2); the reference runs are part of the same sweep (same build).
Phase `heap` (after the decision; it changes nothing in it): the per-seed scatter against heap
size. The winner at M_lim 2.5, 8 seeds each, 1200, 2400 and 4800 discs in geometrically similar
boxes (width and height x sqrt(N / 1200): 250 x 400, 354 x 566, 500 x 800 mm), so that each heap's
flank spans its box as the paper's does. Both angle measures: the column-top line
(surface_fit) and the sampled-flank line of Lethe and Ai et al. (surface_sampled). The rule,
fixed before the runs: the steadier measure is the one with the smaller SD summed over the three
sizes; the scatter falls with size when SD(1200) - SD(4800) exceeds 2 SE of that difference, the
SE of an SD from n seeds taken as SD / sqrt(2 (n - 1)).
Writes OUT/calibration.md and OUT/calibration.json (and a figure where matplotlib is installed).

  tools/calibration_study.py [--phase combos|fig5|sensitivity|heap] [--seeds N] [--jobs N] [--runs DIR] [--out DIR]
                             [--bin PATH] [--analyse-only]
"""
import argparse
import itertools
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paper_analysis as pa  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "scenarios", "paper", "repose.toml")
NU = 0.3  # the scenario's Poisson ratio (checked against each run's derived constants)
RATIOS = {"mindlin": 2 * (1 - NU) / (2 - NU), "g_over_e": 1 / (2 * (1 + NU))}
CHOICES = [("contact.rolling", ['"paper_reduced"', '"paper_literal"']),
           ("contact.slip_reset", ['"spring"', '"spring_dashpot"']),
           ("contact.stiffness_ratio", [repr(RATIOS["mindlin"]), repr(RATIOS["g_over_e"])])]
CAPS = ["0.5", "2.5"]
PAPER_ANGLE = {"0.5": 25.0, "2.5": 35.0}
PAPER_SLOPE = (35.0 - 25.0) / (45.0 - 10.0)
FIG5_FRICTIONS = [10, 15, 20, 25, 30, 34, 40, 45]
# "Today's default" of the rule: the reading scenarios/paper/*.toml state. It was the engine's
# default (paper_reduced, spring) until the 12-seed study put it out of the tie (README).
DEFAULT = ("paper_literal", "spring_dashpot", round(RATIOS["mindlin"], 3))
ANGLE_KEY = "surface_fit.angle_deg"
# A run that missed its scenario's [[expect]] finished all the same: its numbers count.
FINISHED = ("ok", "expectation_failed")
# Phase sensitivity: (name, key, the value as is, the changed values); 8 seeds each.
SENSITIVITY = [("fill", "particles.fill", '"layers"', ['"lattice"']),
               ("tangential damping", "contact.tangential_damping_ratio", "1.0", ["0.3"])]
SENSITIVITY_SEEDS = 8
# Phase heap: (particles, box width, box height), geometrically similar; 8 seeds, M_lim 2.5.
HEAP_SIZES = [(1200, '"250 mm"', '"400 mm"'), (2400, '"354 mm"', '"566 mm"'), (4800, '"500 mm"', '"800 mm"')]
HEAP_MEASURES = {"column tops": ANGLE_KEY, "sampled flank": "surface_sampled.angle_deg"}
HEAP_SEEDS = 8


def sweep_args(phase, combo_values=None):
    """The --vary arguments of a phase (the run folders' names follow from them). fig5 sweeps one
    combination (its TOML values): a sweep varies a full product, so each choice is a --vary of
    one value."""
    if phase == "combos":
        varies = CHOICES + [("contact.rolling_limit", CAPS)]
    else:
        varies = [(k, [v]) for (k, _), v in zip(CHOICES, combo_values)]
        varies += [("contact.friction_particle", [f'"{f} deg"' for f in FIG5_FRICTIONS]), ("contact.rolling_limit", CAPS)]
    out = []
    for key, values in varies:
        out += ["--vary", f"{key}={','.join(values)}"]
    return out


def run_sweep(binary, folder, vary, seeds, jobs, collect):
    cmd = [binary, "sweep", SCENARIO, *vary, "--seeds", str(seeds), "--jobs", str(jobs), "--out", folder]
    if collect:
        cmd.append("--collect")
    res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if res.returncode not in (0, 1, 3, 5):  # 1, 3: a run failed or is not finished; 5: an expectation failed
        sys.exit(f"sweep failed ({res.returncode}): {res.stdout[-2000:]}")
    with open(os.path.join(folder, "sweep.json")) as f:
        return json.load(f)


def sensitivity(binary, runs, winner, jobs, collect):
    """Phase sensitivity: [{factor, value, cap, mean, se, n, shift, shift_se, moves}] against the
    winner as is. The first factor's sweep carries the reference runs (its value as is)."""
    base = [(k, [v]) for (k, _), v in zip(CHOICES, _combo_values(winner))] + [("contact.rolling_limit", CAPS)]
    by_factor, reference, builds = {}, None, set()
    for k, (name, key, as_is, changed) in enumerate(SENSITIVITY):
        values = ([as_is] if k == 0 else []) + changed
        vary = []
        for kk, vv in base + [(key, values)]:
            vary += ["--vary", f"{kk}={','.join(vv)}"]
        folder = os.path.join(runs, "sensitivity_" + name.replace(" ", "_"))
        s = run_sweep(binary, folder, vary, SENSITIVITY_SEEDS, jobs, collect)
        builds.update(builds_of(s, folder))
        by, _ = group(s["runs"], lambda v, key=key: (str(display(v["contact.rolling_limit"])), str(display(v[key]))))
        if k == 0:
            reference = {cap: ang for (cap, val), ang in by.items() if val == str(display(json.loads(as_is)))}
        by_factor[name] = {(cap, val): ang for (cap, val), ang in by.items() if val != str(display(json.loads(as_is)))}
    rows = []
    for name, cells in by_factor.items():
        for (cap, val), ang in sorted(cells.items()):
            m, e = pa.mean_se(ang)
            m0, e0 = pa.mean_se(reference.get(cap, []))
            se = math.hypot(e, e0)
            rows.append({"factor": name, "value": val, "cap": cap, "mean_deg": m, "se_deg": e, "n": len(ang),
                         "reference_mean_deg": m0, "reference_se_deg": e0, "reference_n": len(reference.get(cap, [])),
                         "shift_deg": m - m0, "shift_se_deg": se, "moves": abs(m - m0) > 2 * se,
                         "builds": sorted(builds)})
    return rows


def heap_sizes(binary, runs, winner, jobs, collect):
    """Phase heap: {"sizes": [{particles, width, height, measures: {name: {mean, se, sd, sd_se, n,
    r_squared}}}], "steadier": name, "falls": {name: bool}} (the rule in the docstring)."""
    base = [(k, [v]) for (k, _), v in zip(CHOICES, _combo_values(winner))] + [("contact.rolling_limit", ["2.5"])]
    sizes, builds = [], set()
    for n, width, height in HEAP_SIZES:
        vary = []
        for k, vv in base + [("particles.count", [str(n)]), ("container.width", [width]), ("container.height", [height])]:
            vary += ["--vary", f"{k}={','.join(vv)}"]
        folder = os.path.join(runs, f"heap_similar_{n}")
        s = run_sweep(binary, folder, vary, HEAP_SEEDS, jobs, collect)
        builds.update(builds_of(s, folder))
        done = [r["results"] for r in s["runs"] if r["status"] in FINISHED]
        measures = {}
        for name, key in HEAP_MEASURES.items():
            angles = [r[key] for r in done if r.get(key) is not None]
            m, e = pa.mean_se(angles)
            sd = pa.sd(angles)
            r2 = [r[key.replace("angle_deg", "r_squared")] for r in done if r.get(key.replace("angle_deg", "r_squared")) is not None]
            measures[name] = {"mean_deg": m, "se_deg": e, "sd_deg": sd, "n": len(angles),
                              "sd_se_deg": sd / math.sqrt(2 * (len(angles) - 1)) if len(angles) > 1 else float("nan"),
                              "r_squared": sum(r2) / len(r2) if r2 else float("nan")}
        sizes.append({"particles": n, "width": json.loads(width), "height": json.loads(height), "measures": measures})
    return {"sizes": sizes, **heap_rule(sizes), "builds": sorted(builds)}


def heap_rule(sizes):
    """The phase's rule (docstring) on [{measures: {name: {sd_deg, sd_se_deg}}}], smallest heap first."""
    names = list(sizes[0]["measures"])
    total = {name: sum(z["measures"][name]["sd_deg"] for z in sizes) for name in names}
    falls = {}
    for name in names:
        a, b = sizes[0]["measures"][name], sizes[-1]["measures"][name]
        falls[name] = a["sd_deg"] - b["sd_deg"] > 2 * math.hypot(a["sd_se_deg"], b["sd_se_deg"])
    return {"steadier": min(total, key=total.get), "sd_sum_deg": total, "falls": falls}


def display(v):
    return round(v, 3) if isinstance(v, float) else v


def combo_of(values):
    return tuple(display(values[k]) for k, _ in CHOICES)


def group(runs, key_of):
    """{key: [angle per finished seed]} (runs that did not finish are left out and counted)."""
    out, missing = {}, 0
    for r in runs:
        a = r["results"].get(ANGLE_KEY)
        if r["status"] not in FINISHED or a is None:
            missing += 1
            continue
        out.setdefault(key_of(r["values"]), []).append(a)
    return out, missing


def rank(stats):
    """stats: {combo: {cap: (mean, se, n)}} -> rows sorted by D, each with its tie flag."""
    rows = []
    for combo, caps in stats.items():
        d = sum(abs(caps[c][0] - PAPER_ANGLE[c]) for c in CAPS)
        se = math.sqrt(sum(caps[c][1] ** 2 for c in CAPS))
        rows.append({"combo": combo, "distance_deg": d, "distance_se_deg": se})
    rows.sort(key=lambda r: r["distance_deg"])
    best = rows[0]
    for r in rows:
        r["ties_best"] = r["distance_deg"] - best["distance_deg"] < 2 * math.hypot(best["distance_se_deg"], r["distance_se_deg"])
    return rows


def decide(rows, slopes):
    """The rule's step 3. slopes: {combo: mean slope} for the combinations the fig5 phase ran."""
    tied = [r["combo"] for r in rows if r["ties_best"]]
    if len(tied) == 1:
        return {"winner": tied[0], "how": "smallest distance, no tie"}
    with_slope = [c for c in tied if c in slopes and math.isfinite(slopes[c])]
    if len(with_slope) == len(tied):
        winner = min(tied, key=lambda c: abs(slopes[c] - PAPER_SLOPE))
        return {"winner": winner, "how": f"tie of {len(tied)}; Fig. 5 slope closest to {PAPER_SLOPE:.2f}"}
    keep = DEFAULT if DEFAULT in tied else tied[0]
    return {"winner": keep, "how": f"undecided: tie of {len(tied)} without their Fig. 5 sweeps; "
                                   + ("today's default stays" if keep == DEFAULT else "the smallest distance")}


def label(combo):
    rolling, reset, ratio = combo
    name = "mindlin" if abs(ratio - RATIOS["mindlin"]) < 1e-3 else "G/E"
    return f"{rolling.replace('paper_', '')} cap, {reset.replace('_', '+')} reset, K_t/K_n {ratio:.3f} ({name})"


def combo_stats(sweep):
    by, missing = group(sweep["runs"], lambda v: (combo_of(v), str(display(v["contact.rolling_limit"]))))
    stats = {}
    for (combo, cap), angles in by.items():
        m, se = pa.mean_se(angles)
        stats.setdefault(combo, {})[cap] = (m, se, len(angles), angles)
    stats = {c: s for c, s in stats.items() if all(k in s for k in CAPS)}
    return stats, missing


def check_ratios(sweep, root):
    """The runs' own K_t/K_n must be the one named (the NU above is the scenario's)."""
    for r in sweep["runs"]:
        folder = os.path.join(root, r["dir"])
        path = os.path.join(folder, "summary.json")
        if r["status"] in FINISHED and os.path.exists(path):
            got = pa.summary(folder)["derived"]["stiffness_ratio"]
            want = r["values"]["contact.stiffness_ratio"]
            if abs(got - want) > 1e-9:
                sys.exit(f"{folder}: stiffness_ratio {got}, expected {want}")
            return


def builds_of(sweep, root):
    """The builds (git describe) the finished runs were made with."""
    out = set()
    for r in sweep["runs"]:
        folder = os.path.join(root, r["dir"])
        if r["status"] in FINISHED and os.path.exists(os.path.join(folder, "summary.json")):
            out.add(pa.summary(folder)["build"]["git_describe"])
    return sorted(out)


def write(out, stats, rows, decision, slopes, missing, seeds, builds, sweeps, sens, heap=None):
    os.makedirs(out, exist_ok=True)
    lines = ["# Calibration of the paper's open choices", "",
             "Written by `tools/calibration_study.py` (the rule is in its docstring and below, fixed before the runs). "
             "Repose angle by discharge, `scenarios/paper/repose.toml` (1200 discs, friction 34 deg), "
             "angle = `results.surface_fit.angle_deg`; mean +- SE over the seeds (n per cell).", "",
             "**Rule.** D = |mean(M_lim 0.5) - 25| + |mean(M_lim 2.5) - 35| deg; smallest D wins; a difference "
             "under 2 SE (of the two D's) is a tie, decided by the Fig. 5 slope closest to 0.29 deg/deg.", "",
             "| reading | M_lim 0.5 (paper 25) | M_lim 2.5 (paper 35) | D (deg) | ties the best |",
             "| --- | --- | --- | --- | --- |"]
    for r in rows:
        s = stats[r["combo"]]
        cells = [f"{s[c][0]:.1f} +- {s[c][1]:.1f} (n = {s[c][2]})" for c in CAPS]
        lines.append(f"| {label(r['combo'])} | {cells[0]} | {cells[1]} | {r['distance_deg']:.1f} +- "
                     f"{r['distance_se_deg']:.1f} | {'yes' if r['ties_best'] else 'no'} |")
    lines += ["", f"**Decision:** {label(decision['winner'])} ({decision['how']}).",
              f"Runs not finished or failed (left out): {missing}. Seeds asked: {seeds}. "
              f"Build of the runs: {', '.join(builds)}."]
    if slopes:
        lines += ["", "Fig. 5 slopes (weighted fit, mean of both caps): "
                  + "; ".join(f"{label(c)}: {s:.3f}" for c, s in slopes.items())]
    if sens:
        lines += ["", f"**Sensitivity of the winner** (one factor changed, {SENSITIVITY_SEEDS} seeds each; "
                  f"it moves a cap's angle when the shift exceeds 2 SE; build of these runs: {', '.join(sens[0]['builds'])}):", "",
                  "| factor | M_lim (m g r) | as is | changed | shift | moves |", "| --- | --- | --- | --- | --- | --- |"]
        for r in sens:
            lines.append(f"| {r['factor']} = {r['value']} | {r['cap']} | {r['reference_mean_deg']:.1f} +- "
                         f"{r['reference_se_deg']:.1f} ({r['reference_n']}) | {r['mean_deg']:.1f} +- {r['se_deg']:.1f} "
                         f"({r['n']}) | {r['shift_deg']:+.1f} +- {r['shift_se_deg']:.1f} | {'yes' if r['moves'] else 'no'} |")
    for combo, caps in sweeps.items():
        frictions = [p[0] for p in caps[CAPS[0]]["points"]]
        lines += ["", f"**Fig. 5 sweep, {label(combo)}** (repose angle, deg, mean +- SE (n); the paper's slope 0.29):", "",
                  "| M_lim (m g r) | " + " | ".join(f"{f:g} deg" for f in frictions) + " | slope +- SE |",
                  "| --- | " + " | ".join("---" for _ in frictions) + " | --- |"]
        for cap in CAPS:
            c = caps[cap]
            cells = [f"{m:.1f} +- {e:.1f} ({n})" for _, m, e, n in c["points"]]
            lines.append(f"| {cap} | " + " | ".join(cells) + f" | {c['slope']:.3f} +- {c['slope_se']:.3f} |")
    if heap:
        lines += ["", f"**Scatter against heap size** (the winner at M_lim 2.5, geometrically similar boxes, "
                  f"{HEAP_SEEDS} seeds each; SD +- its SE, SD / sqrt(2 (n - 1)); build of these runs: {', '.join(heap['builds'])}):", "",
                  "| particles | box (width x height) | measure | mean +- SE (n) | SD | mean R^2 |", "| --- | --- | --- | --- | --- | --- |"]
        for z in heap["sizes"]:
            for name, m in z["measures"].items():
                lines.append(f"| {z['particles']} | {z['width']} x {z['height']} | {name} | {m['mean_deg']:.1f} +- {m['se_deg']:.1f} "
                             f"({m['n']}) | {m['sd_deg']:.1f} +- {m['sd_se_deg']:.1f} | {m['r_squared']:.3f} |")
        lines += ["", f"By the rule: the steadier measure is **{heap['steadier']}** (SD summed over the sizes: "
                  + ", ".join(f"{k} {v:.1f} deg" for k, v in heap["sd_sum_deg"].items()) + "); the scatter "
                  + "; ".join(f"of the {k} {'falls' if v else 'does not fall measurably'} from 1200 to 4800 discs"
                              for k, v in heap["falls"].items()) + "."]
    tmp = os.path.join(out, "calibration.md.tmp")
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, os.path.join(out, "calibration.md"))
    data = {"rule": __doc__.split("THE RULE")[1].split("Writes")[0].strip(), "seeds_asked": seeds, "missing_runs": missing,
            "builds": builds,
            "readings": [{"reading": label(r["combo"]), "rolling": r["combo"][0], "slip_reset": r["combo"][1],
                          "stiffness_ratio": r["combo"][2], "distance_deg": r["distance_deg"],
                          "distance_se_deg": r["distance_se_deg"], "ties_best": r["ties_best"],
                          "angles": {c: {"mean_deg": stats[r["combo"]][c][0], "se_deg": stats[r["combo"]][c][1],
                                         "sd_deg": stats[r["combo"]][c][1] * math.sqrt(stats[r["combo"]][c][2]),
                                         "n": stats[r["combo"]][c][2], "angles_deg": stats[r["combo"]][c][3]}
                                     for c in CAPS}} for r in rows],
            "decision": {"reading": label(decision["winner"]), "how": decision["how"]},
            "fig5_slopes": {label(c): s for c, s in slopes.items()},
            "fig5_sweeps": {label(combo): {cap: {"slope": c["slope"], "slope_se": c["slope_se"],
                                                 "points": [{"friction_deg": f, "mean_deg": m, "se_deg": e, "n": n}
                                                            for f, m, e, n in c["points"]]}
                                           for cap, c in caps.items()} for combo, caps in sweeps.items()},
            "sensitivity": sens, "heap_size": heap}
    tmp = os.path.join(out, "calibration.json.tmp")
    with open(tmp, "w") as f:
        json.dump(data, f, indent=2)
    os.replace(tmp, os.path.join(out, "calibration.json"))
    figure(out, stats, rows)
    if sweeps:
        figure_fig5(out, sweeps)


def figure(out, stats, rows):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for k, cap in enumerate(CAPS):
        y = [stats[r["combo"]][cap][0] for r in rows]
        e = [stats[r["combo"]][cap][1] for r in rows]
        x = [i + (k - 0.5) * 0.2 for i in range(len(rows))]
        ax.errorbar(x, y, yerr=e, fmt="o", capsize=3, label=f"M_lim {cap} m g r")
        ax.axhline(PAPER_ANGLE[cap], ls="--", lw=0.8, color=f"C{k}")
    ax.set_xticks(range(len(rows)))
    ax.set_xticklabels([label(r["combo"]).replace(", ", "\n") for r in rows], fontsize=6)
    ax.set_ylabel("repose angle (deg), mean +- SE")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_calibration.png"), dpi=110)
    plt.close(fig)


def figure_fig5(out, sweeps):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, (combo, caps) in enumerate(sweeps.items()):
        for j, cap in enumerate(CAPS):
            c = caps[cap]
            x = [p[0] + (k - 0.5) * 0.6 for p in c["points"]]
            ax.errorbar(x, [p[1] for p in c["points"]], yerr=[p[2] for p in c["points"]], fmt="os"[j] + "-",
                        capsize=3, color=f"C{k}", mfc="none" if j else None,
                        label=f"{label(combo)}, M_lim {cap} (slope {c['slope']:.2f} +- {c['slope_se']:.2f})")
    ax.plot([10, 45], [25, 35], "k--", lw=0.8, label="the paper's Fig. 5 trend (slope 0.29)")
    ax.set_xlabel("particle friction angle (deg)")
    ax.set_ylabel("repose angle (deg), mean +- SE")
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_calibration_fig5.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--phase", choices=["combos", "fig5", "sensitivity", "heap"], default="combos")
    ap.add_argument("--seeds", type=int, default=12)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--runs", default=os.path.join(ROOT, "runs", "calibration"), help="sweep folders")
    ap.add_argument("--out", default=os.path.join(ROOT, "report"), help="where calibration.md goes")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "orehold"))
    ap.add_argument("--analyse-only", action="store_true", help="collect the finished runs, run nothing")
    a = ap.parse_args()
    vary = sweep_args("combos")
    combos_dir = os.path.join(a.runs, "combos")
    sweep = run_sweep(a.bin, combos_dir, vary, a.seeds, a.jobs, collect=a.analyse_only or a.phase != "combos")
    check_ratios(sweep, combos_dir)
    stats, missing = combo_stats(sweep)
    if not stats:
        sys.exit(f"no combination has finished runs at both caps yet ({missing} runs not finished)")
    rows = rank(stats)
    slopes, sweeps = {}, {}
    best_two = [r["combo"] for r in rows[:2]]
    for combo in best_two:
        folder = os.path.join(a.runs, "fig5_" + "_".join(str(x) for x in combo))
        if a.phase != "fig5" and not os.path.isdir(folder):
            continue
        vary5 = sweep_args("fig5", list(_combo_values(combo)))
        s5 = run_sweep(a.bin, folder, vary5, max(6, a.seeds // 2), a.jobs, collect=a.analyse_only or a.phase != "fig5")
        by, _ = group(s5["runs"], lambda v: (str(display(v["contact.rolling_limit"])), v["contact.friction_particle"]))
        caps = []
        for cap in CAPS:
            pts = sorted((float(str(f).split()[0]), *pa.mean_se(ang), len(ang)) for (c, f), ang in by.items() if c == cap)
            slope, slope_se = pa.weighted_slope([p[0] for p in pts], [p[1] for p in pts], [p[2] for p in pts])
            caps.append(slope)
            sweeps.setdefault(combo, {})[cap] = {"points": pts, "slope": slope, "slope_se": slope_se}
        slopes[combo] = sum(caps) / len(caps)
    decision = decide(rows, slopes)
    sens = []
    if a.phase == "sensitivity" or os.path.isdir(os.path.join(a.runs, "sensitivity_fill")):
        sens = sensitivity(a.bin, a.runs, decision["winner"], a.jobs, collect=a.analyse_only or a.phase != "sensitivity")
    heap = None
    if a.phase == "heap" or os.path.isdir(os.path.join(a.runs, f"heap_similar_{HEAP_SIZES[0][0]}")):
        heap = heap_sizes(a.bin, a.runs, decision["winner"], a.jobs, collect=a.analyse_only or a.phase != "heap")
    write(a.out, stats, rows, decision, slopes, missing, a.seeds, builds_of(sweep, combos_dir), sweeps, sens, heap)
    print(open(os.path.join(a.out, "calibration.md")).read())


def _combo_values(combo):
    """The TOML values of a combination, as the combos phase wrote them."""
    for (key, values), want in zip(CHOICES, combo):
        yield next(v for v in values if display(json.loads(v) if v.startswith('"') else float(v)) == want)


if __name__ == "__main__":
    main()
