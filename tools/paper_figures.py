"""Figures and the Markdown page of the paper report, figure by figure as in the paper."""
import math
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_analysis as pa  # noqa: E402


def moving_average(values, n=3):
    """The paper smooths its binned forces by a moving average; n bins, centred."""
    out = []
    for i in range(len(values)):
        lo, hi = max(0, i - n // 2), min(len(values), i + n // 2 + 1)
        out.append(sum(values[lo:hi]) / (hi - lo))
    return out


def finish(fig, axes, path, legend_size=8):
    """Legends and grids on every panel, then save and close."""
    for ax in axes:
        ax.legend(fontsize=legend_size)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def copy_picture(run, dst):
    src = os.path.join(run, "final.png")
    if os.path.exists(src):
        shutil.copyfile(src, dst)


def fig5(out, sweeps, paper):
    fig, axes = plt.subplots(1, len(sweeps), figsize=(5.5 * len(sweeps), 4.2), sharey=True)
    for ax, (reading, by_mlim) in zip(axes, sweeps.items()):
        for m_lim, d in by_mlim.items():
            pts = d["points"]
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] if math.isfinite(p[2]) else 0 for p in pts],
                        fmt="o-", capsize=3, label=f"M_lim = {m_lim} m g r (slope {d['slope_deg_per_deg']:.2f} +- "
                        f"{fmt(d['slope_se'], 2)})")
        ax.axhspan(*paper["repose_range"], color="0.9", label="paper: 25-35 deg")
        ax.plot([10, 45], [25, 35], "k--", lw=0.8, label="the paper's trend (slope 0.29)")
        ax.set_title(reading, fontsize=9)
        ax.set_xlabel("inter-particle friction angle (deg)")
    axes[0].set_ylabel("repose angle (deg), mean +- SE")
    finish(fig, axes, os.path.join(out, "fig5_repose_vs_friction.png"))


def fig7(out, statics):
    fig, axes = plt.subplots(len(statics), 2, figsize=(11, 4.2 * len(statics)))
    for row, (fill, st) in zip(axes, statics.items()):
        b = st["bottom_profile"]
        x = [p["centre_m"] * 1e3 for p in b]
        raw = [p["normal_pa"] / 1e3 for p in b]
        row[0].plot(x, raw, ".", color="0.6", label="DEM, binned")
        row[0].plot(x, moving_average(raw), "-", label="DEM, moving average")
        row[0].axhline(st["janssen_bottom_pa"] / 1e3, color="C1", label="Janssen, K0 = 1 - sin 34")
        row[0].axhline(st["janssen_bottom_repose_pa"] / 1e3, color="C2", ls="--", label="Janssen, K0 from repose angle")
        row[0].axhline(st["hydrostatic_bottom_pa"] / 1e3, color="k", ls=":", label="hydrostatic gamma h")
        row[0].set_xlabel("x along the bottom (mm)")
        row[0].set_ylabel("bottom pressure (kPa)")
        row[0].set_title(f"bottom, filled: {fill}")
        s = st["side_profile"]
        z = [p["z"] * 1e3 for p in s]
        dem = [p["normal_pa"] / 1e3 for p in s]
        row[1].plot(dem, z, ".", color="0.6", label="DEM, binned (mean of both walls)")
        row[1].plot(moving_average(dem), z, "-", label="DEM, moving average")
        row[1].plot([p["janssen_side_pa"] / 1e3 for p in s], z, color="C1", label="Janssen, K0 = 1 - sin 34")
        row[1].plot([p["janssen_side_repose_pa"] / 1e3 for p in s], z, color="C2", ls="--", label="Janssen, K0 from repose")
        row[1].plot([p["rule_side_pa"] / 1e3 for p in s], z, color="k", ls=":", label="rule: rho g (1 - sin psi)(h - z)")
        row[1].plot([p["janssen_side_measured_pa"] / 1e3 for p in s], z, color="C3", ls="-.",
                    label="Janssen, K and wall friction measured in the run")
        row[1].invert_yaxis()
        row[1].set_xlabel("side-wall pressure (kPa)")
        row[1].set_ylabel("depth below the surface (mm)")
        row[1].set_title(f"side walls, filled: {fill}")
    finish(fig, axes.flatten(), os.path.join(out, "fig7_pressure_profiles.png"), legend_size=7)


def fig8(out, static_stats):
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, (key, jkey, title) in zip(axes, (("bottom_mean_pa", "janssen_bottom_pa", "(a) bottom"),
                                            ("side_mean_pa", "janssen_side_mean_pa", "(b) side walls"))):
        names, vals, errs = [], [], []
        for fill, st in static_stats.items():
            names.append(f"DEM {fill}")
            vals.append(st[key]["mean"] / 1e3)
            errs.append(st[key]["se"] / 1e3 if math.isfinite(st[key]["se"]) else 0)
        names.append("Janssen")
        vals.append(static_stats["layers"][jkey]["mean"] / 1e3)
        errs.append(0)
        ax.bar(names, vals, yerr=errs, capsize=4, color=["C0", "C4", "C1"][: len(vals)])
        ax.set_title(f"mean pressure, {title} (mean +- SE over seeds)")
        ax.set_ylabel("kPa")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_mean_pressure.png"), dpi=110)
    plt.close(fig)


def fig9(out, tilts):
    """tilts: {method: {deg: [each seed's increments]}}; per bin the mean over the seeds, +- SE."""
    for method, by_deg in tilts.items():
        fig, axes = plt.subplots(1, 3, figsize=(13, 4))
        n = 0
        for deg, incs in sorted(by_deg.items(), key=lambda kv: int(kv[0])):
            n = len(incs)
            for ax, key in zip(axes, ("low_wall", "high_wall", "bottom")):
                rows = pa.mean_profile([inc[key] for inc in incs])
                pos = [r[0] * 1e3 for r in rows]
                dp, se = [r[1] for r in rows], [r[2] if math.isfinite(r[2]) else 0.0 for r in rows]
                if key == "bottom":
                    ax.errorbar(pos, dp, yerr=se, fmt="-o", ms=3, capsize=2, label=f"{deg} deg")
                else:
                    ax.errorbar(dp, pos, xerr=se, fmt="-o", ms=3, capsize=2, label=f"{deg} deg")
        for ax, title in zip(axes, ("low (left) wall", "high (right) wall", "bottom")):
            ax.set_title(f"pressure increment, {title}")
            ax.axvline(0, color="k", lw=0.5) if title != "bottom" else ax.axhline(0, color="k", lw=0.5)
        axes[0].set_xlabel("kPa"), axes[1].set_xlabel("kPa"), axes[2].set_ylabel("kPa")
        axes[0].set_ylabel("height above the bottom (mm)")
        axes[2].set_xlabel("x along the bottom (mm)")
        fig.suptitle(f"tilted by rotating the {method}: per bin mean +- SE over {n} seed(s)")
        finish(fig, axes, os.path.join(out, f"fig9_tilt_increments_{method}.png"))


def fig_k(out, statics):
    fig, axes = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
    for fill, st in statics.items():
        s = st["side_profile"]
        z = [p["z"] * 1e3 for p in s]
        axes[0].plot([p["K"] for p in s], z, "-o", ms=3, label=fill)
        axes[1].plot([p["mobilised"] for p in s], z, "-o", ms=3, label=fill)
    axes[0].axvline(st["k0"], color="C1", label="K0 = 1 - sin 34")
    axes[0].set_xlabel("lateral stress ratio K = sigma_y / sigma_z")
    axes[1].set_xlabel("mobilised wall friction |tau| / (tan phi_w sigma_y)")
    axes[0].set_ylabel("depth below the surface (mm)")
    axes[0].invert_yaxis()  # shared: both panels
    finish(fig, axes, os.path.join(out, "fig_k_and_friction.png"))


def write_figures(out, R, sweeps, statics, static_stats, tilts, paper):
    copy_picture(R("repose_plain_s1"), os.path.join(out, "fig3_repose_plain_discs.png"))
    copy_picture(R("repose_r0_f34_m0.5_s1"), os.path.join(out, "fig4a_repose_mlim_0.5.png"))
    copy_picture(R("repose_r0_f34_m2.5_s1"), os.path.join(out, "fig4b_repose_mlim_2.5.png"))
    copy_picture(R("static_layers_s1"), os.path.join(out, "fig6_static_forces.png"))
    fig5(out, sweeps, paper)
    fig7(out, statics)
    fig8(out, static_stats)
    fig9(out, tilts)
    fig_k(out, statics)


def fmt(x, d=1):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{d}f}"


def pm(d, digits=1, scale=1.0):
    """'mean +- SE' of a {mean, se} dict (values times scale)."""
    return f"{fmt(d['mean'] * scale, digits)} +- {fmt(d['se'] * scale, digits)}"


def write_page(out, results, main_stats, by_reading, sweeps, static_stats, tilt_stats, paper, readings, default_reading, extra=()):
    L = []
    L.append("# orehold against Yoshikawa, Maeda & Etoh (2007)\n")
    L.append(f"Mode: **{results['mode']}**; the runs took {results['wall_seconds'] / 60:.1f} min on this machine "
             f"({os.cpu_count()} cores, one run per core). "
             "Every number below is measured in the runs under `runs/`; nothing is copied from the paper "
             "except the column headed 'paper'. A mean from random packings is given as mean +- standard error "
             "over the seeds (n seeds); SD is the per-seed scatter.\n")
    L.append(f"Reading of the paper where it is silent: **{default_reading}** (the default, chosen by the "
             "calibration study, [calibration.md](calibration.md)); the runner-up is run beside it.\n")
    L.append("## Summary table\n")
    L.append("| quantity | orehold | paper |")
    L.append("| --- | --- | --- |")
    st = main_stats["0"]
    L.append(f"| repose angle, plain discs (no rolling resistance), friction 34 deg | {fmt(st['mean_deg'])} +- {fmt(st['se_deg'])} deg "
             f"(n = {st['n']}, SD {fmt(st['sd_deg'])}) | small (no value given) |")
    for reading, by in by_reading.items():
        tag = "default" if reading == default_reading else "runner-up"
        for m_lim, ref in (("0.5", "25 deg"), ("2.5", "35 deg")):
            st = by[m_lim]
            L.append(f"| repose angle, friction 34 deg, M_lim = {m_lim} m g r ({tag}) | {fmt(st['mean_deg'])} +- {fmt(st['se_deg'])} deg "
                     f"(n = {st['n']}, SD {fmt(st['sd_deg'])}) | {ref} |")
    for reading, by in sweeps.items():
        tag = "default" if reading == default_reading else "runner-up"
        L.append(f"| Fig. 5 slope ({tag}), M_lim 0.5 / 2.5 (weighted fit) | {fmt(by['0.5']['slope_deg_per_deg'], 2)} +- "
                 f"{fmt(by['0.5']['slope_se'], 2)} / {fmt(by['2.5']['slope_deg_per_deg'], 2)} +- {fmt(by['2.5']['slope_se'], 2)} deg/deg "
                 "| ~0.29 (25 -> 35 deg over 10 -> 45 deg) |")
    st = static_stats["layers"]
    n = st["ratio_bottom"]["n"]
    L.append(f"| DEM / Janssen, mean bottom pressure (poured in layers) | {pm(st['ratio_bottom'], 2)} (n = {n}) | 'slightly higher' (> 1) |")
    L.append(f"| DEM / Janssen, mean side pressure (poured in layers) | {pm(st['ratio_side'], 2)} (n = {n}) | 'slightly higher' (> 1) |")
    L.append(f"| DEM / Janssen with the K and wall friction measured in the run, bottom / side | {pm(st['ratio_bottom_measured'], 2)} / "
             f"{pm(st['ratio_side_measured'], 2)} (n = {n}) | - |")
    L.append(f"| force balance (bottom normal + side shear) / weight | {pm(st['force_balance'], 5)} | - |")
    for deg, inc in sorted(tilt_stats["walls"].items(), key=lambda kv: int(kv[0])):
        L.append(f"| tilt {deg} deg: mean increment low wall / high wall / bottom (n = {inc['bottom_mean']['n']}) | "
                 f"{pm(inc['low_wall_mean'], 2)} / {pm(inc['high_wall_mean'], 2)} / {pm(inc['bottom_mean'], 2)} kPa | Fig. 9 (no numbers) |")
    L.append("")

    L.append("## 1. Repose angle by discharge (Figs. 3-5)\n")
    rs = results["repose_setup"]
    L.append(f"{rs['particles']} discs of {rs['classes']} radii {rs['radii_mm'][0]:.1f}-{rs['radii_mm'][1]:.1f} mm are poured in {results['repose_setup']['layers']} layers into a "
             f"{results['repose_setup']['width_mm']:.0f} mm wide box; its right "
             "wall is removed; particles leaving over the floor's edge are taken out; when motion stops the "
             "angle is the slope of a line fitted to the tops of the columns (one largest diameter wide) of what "
             "remains, leaving out 15 % of the heap's width at the crest and at the toe. Each seed is one run.\n")
    L.append("| reading | M_lim (m g r) | angles (deg) | mean +- SE (n) | SD |")
    L.append("| --- | --- | --- | --- | --- |")
    rows = [("plain discs", "0", main_stats["0"])] + [(r, m, by[m]) for r, by in by_reading.items() for m in ("0.5", "2.5")]
    for reading, m_lim, stt in rows:
        L.append(f"| {reading} | {m_lim} | {', '.join(fmt(a) for a in stt['angles_deg'])} | {fmt(stt['mean_deg'])} +- "
                 f"{fmt(stt['se_deg'])} ({stt['n']}) | {fmt(stt['sd_deg'])} |")
    L.append("\nPlain discs (Fig. 3 reading: no cap) | M_lim = 0.5 (Fig. 4a) | M_lim = 2.5 (Fig. 4b), the default reading, seed 1:\n")
    L.append("![plain](fig3_repose_plain_discs.png) ![a](fig4a_repose_mlim_0.5.png) "
             "![b](fig4b_repose_mlim_2.5.png)\n")
    L.append("Distance to the paper's two angles, D = |mean(0.5) - 25| + |mean(2.5) - 35| (the calibration study's rule):\n")
    for reading, by in by_reading.items():
        d = abs(by["0.5"]["mean_deg"] - 25.0) + abs(by["2.5"]["mean_deg"] - 35.0)
        se = math.hypot(by["0.5"]["se_deg"], by["2.5"]["se_deg"])
        L.append(f"- {reading}: D = {fmt(d)} +- {fmt(se)} deg.")
    L.append("\nFig. 5, repose angle against friction (mean +- SE per point; the slope of the weighted fit, "
             "weights 1/SE^2, with its SE):\n")
    L.append("![fig5](fig5_repose_vs_friction.png)\n")
    for reading, by in sweeps.items():
        phis = [p[0] for p in by["0.5"]["points"]]
        L.append(f"**{reading}**\n")
        L.append("| M_lim (m g r) | " + " | ".join(f"{phi} deg" for phi in phis) + " | slope +- SE |")
        L.append("| --- | " + " | ".join("---" for _ in phis) + " | --- |")
        for m_lim, d in by.items():
            L.append(f"| {m_lim} | " + " | ".join(f"{fmt(p[1])} +- {fmt(p[2])} ({p[3]})" for p in d["points"]) +
                     f" | {fmt(d['slope_deg_per_deg'], 3)} +- {fmt(d['slope_se'], 3)} |")
        L.append("")

    L.append("## 2. Static pressure in the 400 x 450 mm box (Figs. 6-8)\n")
    L.append(f"{results['static_setup']['particles']} discs in a {results['static_setup']['width_mm']:.0f} mm wide box, M_lim = 2.5 m g r "
             "(the 35-deg repose case), settled. Janssen's curves use the bulk "
             "unit weight measured in the run (particle mass / area below the measured surface), C1 = 2 tan(phi_w)/B, "
             "K0 = 1 - sin(phi_i) with phi_i = the particle friction angle and with phi_i = the measured repose angle; the third line is "
             "the classification-rule linear pressure rho g (1 - sin psi)(h - z), psi = the measured repose angle. "
             "K(z) = sigma_y / sigma_z with sigma_z(z) from the force balance of the material above z (its weight "
             "less the wall shear above z). Two fillings: all particles released at once from the lattice, and "
             f"poured in {results['static_setup']['layers']} layers, each settled before the next. Janssen's formula is then tested itself: the same "
             "formula with the run's own mean K and mobilised wall friction (mu_w = tan(phi_w) x the mobilised "
             "fraction) in place of K0 and tan(phi_w); 'profile error' is the RMS difference from the DEM side "
             "profile over the mean side pressure. Each entry is mean +- SE over the seeds; the figures show seed 1.\n")
    L.append("![fig6](fig6_static_forces.png)\n")
    L.append("| filling | n | surface (mm) | DEM bottom (kPa) | Janssen bottom | ratio | DEM side mean | Janssen side | ratio | "
             "ratios with K0 from repose | mean K | mobilised wall friction | ratios with measured K and friction | profile error | "
             "bottom share of weight | force balance |")
    L.append("| --- " * 16 + "|")
    for fill, s in static_stats.items():
        L.append(f"| {fill} | {s['ratio_bottom']['n']} | {pm(s['surface_height_m'], 0, 1e3)} | {pm(s['bottom_mean_pa'], 2, 1e-3)} | "
                 f"{pm(s['janssen_bottom_pa'], 2, 1e-3)} | {pm(s['ratio_bottom'], 2)} | {pm(s['side_mean_pa'], 2, 1e-3)} | "
                 f"{pm(s['janssen_side_mean_pa'], 2, 1e-3)} | {pm(s['ratio_side'], 2)} | "
                 f"{pm(s['ratio_bottom_repose'], 2)} / {pm(s['ratio_side_repose'], 2)} | {pm(s['lateral_ratio_K'], 2)} | "
                 f"{pm(s['wall_friction_mobilised'], 2)} | {pm(s['ratio_bottom_measured'], 2)} / {pm(s['ratio_side_measured'], 2)} | "
                 f"{pm(s['side_rms_error_measured'], 2)} | {pm(s['bottom_share_of_weight'], 3)} | {pm(s['force_balance'], 5)} |")
    L.append("\n![fig7](fig7_pressure_profiles.png)\n")
    L.append("![fig8](fig8_mean_pressure.png)\n")
    L.append("![K](fig_k_and_friction.png)\n")

    L.append("## 3. Tilted box (Fig. 9)\n")
    ts = results["tilt_setup"]
    L.append(f"From the settled box ({ts['particles']} discs poured in layers), the walls rotate counter-clockwise about the bottom centre "
             f"over {ts['duration_s']:g} s, then hold {ts['run_after_s']:g} s; pressures are averaged over the last {ts['window_s']:g} s. "
             f"{ts['seeds']} seed(s) per angle. The increment is tilted minus a run of the same procedure and seed with a 0-deg "
             "tilt, so both are measured at the same time after settling; mean +- SE over the seeds. The left wall is the low wall. "
             "Each seed's tilt runs begin where the layered static box of that seed ended its fill (`procedure.start_from`; "
             "bit for bit the runs that fill themselves), so the fill is computed once per seed.")
    if "gravity" in tilt_stats:
        for deg, g in sorted(tilt_stats["gravity"].items()):
            w = tilt_stats["walls"].get(deg)
            if w:
                L.append(f" Tilted {deg} deg by rotating gravity instead (walls fixed), the mean increments are "
                         f"{pm(g['low_wall_mean'], 2)} / {pm(g['high_wall_mean'], 2)} / {pm(g['bottom_mean'], 2)} kPa (low wall / "
                         f"high wall / bottom) against {pm(w['low_wall_mean'], 2)} / {pm(w['high_wall_mean'], 2)} / "
                         f"{pm(w['bottom_mean'], 2)} kPa with the walls rotating.")
    L.append("\n")
    L.append("| tilt | method | n | low wall mean (kPa) | high wall mean | bottom mean |")
    L.append("| --- | --- | --- | --- | --- | --- |")
    for method, by in tilt_stats.items():
        for deg, inc in sorted(by.items(), key=lambda kv: int(kv[0])):
            L.append(f"| {deg} deg | {method} | {inc['bottom_mean']['n']} | {pm(inc['low_wall_mean'], 2)} | "
                     f"{pm(inc['high_wall_mean'], 2)} | {pm(inc['bottom_mean'], 2)} |")
    for method in tilt_stats:
        L.append(f"\n![fig9 {method}](fig9_tilt_increments_{method}.png)")
    L.append("")
    L.extend(extra)
    L.append("\n## Where the time goes\n")
    L.append("Each experiment's runs, one core per run (the wall time each run's summary.json records); the report "
             f"ran them {os.cpu_count()} at a time, longest first. A tilt run's time excludes its fill, which its static run's includes.\n")
    L.append("| experiment | runs | core minutes | share |")
    L.append("| --- | --- | --- | --- |")
    times = results["core_seconds_by_experiment"]
    total = sum(t["core_s"] for t in times.values())
    for exp, t in sorted(times.items(), key=lambda kv: -kv[1]["core_s"]):
        L.append(f"| {exp} | {t['runs']} | {t['core_s'] / 60:.1f} | {100 * t['core_s'] / total:.0f} % |")
    L.append(f"| all | {sum(t['runs'] for t in times.values())} | {total / 60:.1f} | 100 % |")
    L.append("\n## Readings where the paper is silent\n")
    for reading, sets in readings.items():
        L.append(f"- {reading}: " + (f"`{' '.join(sets)}`" if sets else "the scenarios as shipped") +
                 (" (default)" if reading == default_reading else " (runner-up)"))
    L.append("- Tilt: walls rotate about the bottom centre; `method = \"gravity\"` rotates gravity instead.")
    L.append("- Radii 3.0-5.0 mm (scenarios/paper/README.md), density 3000 kg/m3, nu = 0.3, "
             "tangential damping critical (zeta_t = 1).")
    with open(os.path.join(out, "index.md"), "w") as f:
        f.write("\n".join(L) + "\n")
