"""The shape study of the report: discs with and without the paper's rotation cap against
polygons of 5, 6 and 8 sides and irregular ones (no cap), in the repose test and the static box.

plan() lists the runs, analyse() turns their folders into the numbers of results.json's
`shape_study`, figure() and section() draw and describe them."""
import math
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_analysis as pa  # noqa: E402
from paper_figures import finish  # noqa: E402

DISC_MLIMS = (0.0, 0.5, 1.0, 2.5, 5.0)
POLYGONS = {"polygon_5": ["particles.sides=5"], "polygon_6": ["particles.sides=6"], "polygon_8": ["particles.sides=8"]}


def families():
    """family -> (repose scenario, static scenario, extra --set)."""
    out = {}
    for m in DISC_MLIMS:
        name = "disc" if m == 0 else f"disc_cap_{m:g}"
        # Capped: the scenarios' reading of the cap; uncapped: no rolling resistance at all.
        sets = ['contact.rolling="none"'] if m == 0 else [f"contact.rolling_limit={m}"]
        out[name] = ("paper/repose.toml", "paper/static_box.toml", sets)
    for name, sets in POLYGONS.items():
        out[name] = ("shapes/repose_polygons.toml", "shapes/static_polygons.toml", sets)
    out["polygon_irregular"] = ("shapes/irregular_polygons.toml", "shapes/static_polygons.toml",
                                ['particles.polygon="irregular"', "particles.sides=7", "particles.elongation=1.4",
                                 "particles.angularity=0.25"])
    return out


def plan(quick):
    """Runs (name, scenario, --set), all families at one size: polygons cost about ten times a
    disc per step, so the study uses smaller heaps and boxes than the paper runs."""
    seeds = [1] if quick else list(range(1, 7))  # 6 per family: enough to tell 2 deg apart (SE about 1.5 deg at 600 particles)
    n_repose, width, n_static = (200, "110 mm", 300) if quick else (600, "180 mm", 600)
    repose_size = [f"particles.count={n_repose}", f'container.width="{width}"', 'container.height="300 mm"']
    static_size = [f"particles.count={n_static}"]
    jobs = []
    for fam, (rep, st, sets) in families().items():
        for seed in seeds:
            jobs.append({"name": f"shape_repose_{fam}_s{seed}", "scenario": rep, "sets": sets + repose_size + [f"seed={seed}"],
                         "exp": "shape_repose", "family": fam, "seed": seed})
        jobs.append({"name": f"shape_static_{fam}", "scenario": st, "sets": sets + static_size + ['output.color_by="force"'],
                     "exp": "shape_static", "family": fam})
    return jobs


def analyse(R, jobs, repose_for_k0):
    fams = families()
    out = {}
    for fam in fams:
        angles = [pa.summary(R(j["name"]))["results"]["surface_fit"]["angle_deg"] for j in jobs
                  if j["exp"] == "shape_repose" and j["family"] == fam]
        m, se = pa.mean_se(angles)
        st_run = R(next(j["name"] for j in jobs if j["exp"] == "shape_static" and j["family"] == fam))
        st = pa.static_analysis(st_run, repose_for_k0)
        out[fam] = {"repose_angle_deg": m, "repose_angle_se_deg": se, "angles_deg": angles,
                    "janssen_ratio_bottom": st["ratio_bottom"], "janssen_ratio_side": st["ratio_side"],
                    "particle_steps_per_s": pa.summary(st_run)["timings"]["particle_steps_per_s"],
                    "force_balance": st["force_balance"]}
    curve = [(m, out["disc" if m == 0 else f"disc_cap_{m:g}"]["repose_angle_deg"]) for m in DISC_MLIMS]
    disc_speed = out["disc"]["particle_steps_per_s"]
    polygons = [f for f in out if f.startswith("polygon")]
    for fam in polygons:
        d = out[fam]
        m, se = d["repose_angle_deg"], d["repose_angle_se_deg"]
        d["equivalent_mlim"] = pa.interpolate_x(curve, m)
        # The polygon's own scatter carried through the disc curve: M_lim at mean -+ SE (None: off the curve).
        d["equivalent_mlim_range"] = [pa.interpolate_x(curve, m - se), pa.interpolate_x(curve, m + se)] if math.isfinite(se) else None
        d["speed_ratio_to_disc"] = d["particle_steps_per_s"] / disc_speed
    # Every pair of polygon families, ordered by mean angle: differ (beyond 2 SE) or tie.
    order = sorted(polygons, key=lambda f: -out[f]["repose_angle_deg"])
    comparisons = []
    for i, a in enumerate(order):
        for b in order[i + 1:]:
            diff, se, differs = pa.differ(out[a]["repose_angle_deg"], out[a]["repose_angle_se_deg"],
                                          out[b]["repose_angle_deg"], out[b]["repose_angle_se_deg"])
            comparisons.append({"higher": a, "lower": b, "difference_deg": diff, "se_deg": se, "differ": differs})
    return {"families": out, "polygon_comparisons": comparisons, "seeds_per_family": len(out["disc"]["angles_deg"])}


def _finite(x):
    return x if x is not None and math.isfinite(x) else 0.0


def figure(out_dir, study):
    study = study["families"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ms = list(DISC_MLIMS)
    fams = ["disc" if m == 0 else f"disc_cap_{m:g}" for m in ms]
    ax.errorbar(ms, [study[f]["repose_angle_deg"] for f in fams], yerr=[_finite(study[f]["repose_angle_se_deg"]) for f in fams],
                fmt="o-", color="k", label="discs with the paper's cap")
    for k, fam in enumerate(f for f in study if f.startswith("polygon")):
        m, se = study[fam]["repose_angle_deg"], _finite(study[fam]["repose_angle_se_deg"])
        ax.axhspan(m - se, m + se, color=f"C{k}", alpha=0.3)
        ax.axhline(m, color=f"C{k}", label=f"{fam} (no cap)")
    ax.set_xlabel("M_lim (m g r)")
    ax.set_ylabel("repose angle (deg)")
    ax.set_title("repose angle: capped discs against polygons (bands: mean +- SE)")
    finish(fig, [ax], os.path.join(out_dir, "fig_shapes_repose_vs_mlim.png"))
    for fam in ("polygon_6", "polygon_irregular"):
        for kind in ("repose", "static"):
            src = os.path.join(out_dir, "runs", f"shape_{kind}_{fam}" + ("_s1" if kind == "repose" else ""), "final.png")
            if os.path.exists(src):
                shutil.copyfile(src, os.path.join(out_dir, f"fig_shapes_{kind}_{fam}.png"))


def section(study, fmt):
    fams, n = study["families"], study["seeds_per_family"]
    L = ["## 4. Shape study: polygons against capped discs\n",
         "The repose test and the static box with each particle family; polygons have the area of the disc they "
         f"replace (same size distribution) and no rotation cap. Repose angles are mean +- SE over {n} seed(s) per "
         "family. The equivalent M_lim is where the capped-disc curve reaches the polygon family's mean angle, and "
         "in brackets where it reaches the mean -+ one SE (none: outside the curve). Speed: particle-steps/s over "
         "the whole static run (seed 1), one core.\n",
         "| family | repose angle (deg) | SD | DEM/Janssen bottom | equivalent M_lim (m g r) | particle-steps/s | speed / disc |",
         "| --- | --- | --- | --- | --- | --- | --- |"]
    mlim = lambda x: "none" if x is None else fmt(x, 2)
    for fam, d in fams.items():
        eq = "-"
        if fam.startswith("polygon"):
            rng = d["equivalent_mlim_range"]
            eq = mlim(d["equivalent_mlim"]) + (f" [{mlim(rng[0])}, {mlim(rng[1])}]" if rng else "")
        L.append(f"| {fam} | {fmt(d['repose_angle_deg'])} +- {fmt(d['repose_angle_se_deg'])} | {fmt(pa.sd(d['angles_deg']))} | "
                 f"{fmt(d['janssen_ratio_bottom'], 2)} | {eq} | {d['particle_steps_per_s']:.3g} | {fmt(d.get('speed_ratio_to_disc', 1.0), 2)} |")
    L.append("\nThe polygon families against each other, by the rule stated before the runs: two families differ when "
             "their mean angles lie more than 2 SE of the difference apart (sqrt(SE1^2 + SE2^2)); otherwise a tie.\n")
    L.append("| higher | lower | difference (deg) | SE | verdict |")
    L.append("| --- | --- | --- | --- | --- |")
    for c in study["polygon_comparisons"]:
        L.append(f"| {c['higher']} | {c['lower']} | {fmt(c['difference_deg'])} | {fmt(c['se_deg'])} | "
                 f"{'differ' if c['differ'] else ('tie' if math.isfinite(c['se_deg']) else 'undecided (one seed)')} |")
    L.append("\n![shapes](fig_shapes_repose_vs_mlim.png)\n")
    L.append("Hexagons and irregular polygons after discharge and settled in the box:\n")
    L.append("![hex repose](fig_shapes_repose_polygon_6.png) ![irregular repose](fig_shapes_repose_polygon_irregular.png)\n")
    L.append("![hex static](fig_shapes_static_polygon_6.png) ![irregular static](fig_shapes_static_polygon_irregular.png)\n")
    return L
