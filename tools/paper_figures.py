"""Figures and the Markdown page of the paper report, figure by figure as in the paper."""
import math
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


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
    fig, axes = plt.subplots(1, len(sweeps), figsize=(5 * len(sweeps), 4), sharey=True)
    for ax, (reading, by_mlim) in zip(axes, sweeps.items()):
        for m_lim, d in by_mlim.items():
            xs = [p[0] for p in d["points"]]
            ys = [p[1] for p in d["points"]]
            ax.plot(xs, ys, "o-", label=f"M_lim = {m_lim} m g r (slope {d['slope_deg_per_deg']:.2f})")
        ax.axhspan(*paper["repose_range"], color="0.9", label="paper: 25-35 deg")
        ax.set_title(reading)
        ax.set_xlabel("inter-particle friction angle (deg)")
    axes[0].set_ylabel("repose angle (deg)")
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
        row[1].invert_yaxis()
        row[1].set_xlabel("side-wall pressure (kPa)")
        row[1].set_ylabel("depth below the surface (mm)")
        row[1].set_title(f"side walls, filled: {fill}")
    finish(fig, axes.flatten(), os.path.join(out, "fig7_pressure_profiles.png"), legend_size=7)


def fig8(out, statics):
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, (key, jkey, title) in zip(axes, (("bottom_mean_pa", "janssen_bottom_pa", "(a) bottom"),
                                            ("side_mean_pa", "janssen_side_mean_pa", "(b) side walls"))):
        names, vals = [], []
        for fill, st in statics.items():
            names.append(f"DEM {fill}")
            vals.append(st[key] / 1e3)
        names.append("Janssen")
        vals.append(next(iter(statics.values()))[jkey] / 1e3)
        ax.bar(names, vals, color=["C0", "C4", "C1"][: len(vals)])
        ax.set_title(f"mean pressure, {title}")
        ax.set_ylabel("kPa")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8_mean_pressure.png"), dpi=110)
    plt.close(fig)


def fig9(out, tilts):
    for method, by_deg in tilts.items():
        fig, axes = plt.subplots(1, 3, figsize=(13, 4))
        for deg, inc in sorted(by_deg.items(), key=lambda kv: int(kv[0])):
            for ax, key in zip(axes, ("low_wall", "high_wall", "bottom")):
                rows = inc[key]
                pos = [r[0] * 1e3 for r in rows]
                dp = moving_average([r[1] for r in rows])
                if key == "bottom":
                    ax.plot(pos, dp, "-o", ms=3, label=f"{deg} deg")
                else:
                    ax.plot(dp, pos, "-o", ms=3, label=f"{deg} deg")
        for ax, title in zip(axes, ("low (left) wall", "high (right) wall", "bottom")):
            ax.set_title(f"pressure increment, {title}")
            ax.axvline(0, color="k", lw=0.5) if title != "bottom" else ax.axhline(0, color="k", lw=0.5)
        axes[0].set_xlabel("kPa"), axes[1].set_xlabel("kPa"), axes[2].set_ylabel("kPa")
        axes[0].set_ylabel("height above the bottom (mm)")
        axes[2].set_xlabel("x along the bottom (mm)")
        fig.suptitle(f"tilted by rotating the {method}")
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


def write_figures(out, R, main_stats, sweeps, statics, tilts, paper):
    copy_picture(R("repose_main_m0.0_s1"), os.path.join(out, "fig3_repose_plain_discs.png"))
    copy_picture(R("repose_main_m0.5_s1"), os.path.join(out, "fig4a_repose_mlim_0.5.png"))
    copy_picture(R("repose_main_m2.5_s1"), os.path.join(out, "fig4b_repose_mlim_2.5.png"))
    copy_picture(R("static_layers"), os.path.join(out, "fig6_static_forces.png"))
    fig5(out, sweeps, paper)
    fig7(out, statics)
    fig8(out, statics)
    fig9(out, tilts)
    fig_k(out, statics)


def fmt(x, d=1):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{d}f}"


def write_page(out, results, main_stats, sweeps, statics, tilts, paper, readings, default_reading, extra=()):
    L = []
    L.append("# orehold against Yoshikawa, Maeda & Etoh (2007)\n")
    L.append(f"Mode: **{results['mode']}**; the runs took {results['wall_seconds'] / 60:.1f} min on this machine. "
             "Every number below is measured in the runs under `runs/`; nothing is copied from the paper "
             "except the column headed 'paper'.\n")
    L.append("## Summary table\n")
    L.append("| quantity | orehold | paper |")
    L.append("| --- | --- | --- |")
    for m_lim, ref in (("0", "small (no value given)"), ("0.5", "25 deg"), ("2.5", "35 deg")):
        st = main_stats[m_lim]
        L.append(f"| repose angle, friction 34 deg, M_lim = {m_lim} m g r | {fmt(st['mean_deg'])} +- {fmt(st['se_deg'])} deg "
                 f"(n = {st['n']}) | {ref} |")
    for reading, by in sweeps.items():
        L.append(f"| Fig. 5 slope ({reading}), M_lim 0.5 / 2.5 | {fmt(by['0.5']['slope_deg_per_deg'], 2)} / "
                 f"{fmt(by['2.5']['slope_deg_per_deg'], 2)} deg/deg | ~0.29 (25 -> 35 deg over 10 -> 45 deg) |")
    st = statics["layers"]
    L.append(f"| DEM / Janssen, mean bottom pressure (poured in layers) | {fmt(st['ratio_bottom'], 2)} | 'slightly higher' (> 1) |")
    L.append(f"| DEM / Janssen, mean side pressure (poured in layers) | {fmt(st['ratio_side'], 2)} | 'slightly higher' (> 1) |")
    L.append(f"| force balance (bottom normal + side shear) / weight | {results['force_balance']:.5f} | - |")
    for deg, inc in sorted(results["tilt_increment_kpa"].items(), key=lambda kv: int(kv[0])):
        L.append(f"| tilt {deg} deg: mean increment low wall / high wall / bottom | {fmt(inc['low_wall_mean'], 2)} / "
                 f"{fmt(inc['high_wall_mean'], 2)} / {fmt(inc['bottom_mean'], 2)} kPa | Fig. 9 (no numbers) |")
    L.append("")

    L.append("## 1. Repose angle by discharge (Figs. 3-5)\n")
    L.append(f"{results['repose_setup']['particles']} discs of 9 radii 3.0-5.0 mm are poured in 3 layers into a "
             f"{results['repose_setup']['width_mm']:.0f} mm wide box; its right "
             "wall is removed; particles leaving over the floor's edge are taken out; when motion stops the "
             "angle is the slope of a line fitted to the tops of the columns (one largest diameter wide) of what "
             "remains, leaving out 15 % of the heap's width at the crest and at the toe. Each seed is one run; "
             "the spread is the standard error over seeds.\n")
    L.append("| M_lim (m g r) | angles (deg) | mean +- SE |")
    L.append("| --- | --- | --- |")
    for m_lim, stt in main_stats.items():
        L.append(f"| {m_lim} | {', '.join(fmt(a) for a in stt['angles_deg'])} | {fmt(stt['mean_deg'])} +- {fmt(stt['se_deg'])} |")
    L.append("\nPlain discs (Fig. 3 reading: no cap) | M_lim = 0.5 (Fig. 4a) | M_lim = 2.5 (Fig. 4b):\n")
    L.append("![plain](fig3_repose_plain_discs.png) ![a](fig4a_repose_mlim_0.5.png) "
             "![b](fig4b_repose_mlim_2.5.png)\n")
    L.append("Fig. 5, repose angle against friction, for each reading of the cap rule and the slip reset:\n")
    L.append("![fig5](fig5_repose_vs_friction.png)\n")
    # Which reading is closest to the paper: distance of the two M_lim curves to 25-35 deg at 34 deg.
    best, best_err = None, float("inf")
    for reading, by in sweeps.items():
        err = 0.0
        for m_lim, target in (("0.5", 25.0), ("2.5", 35.0)):
            pts = by[m_lim]["points"]
            near = min(pts, key=lambda p: abs(p[0] - 34))
            err += abs(near[1] - target)
        L.append(f"- {reading}: at the friction nearest 34 deg, |angle - paper| summed over M_lim 0.5 and 2.5 = {err:.1f} deg; "
                 f"slopes {fmt(by['0.5']['slope_deg_per_deg'], 2)} and {fmt(by['2.5']['slope_deg_per_deg'], 2)} deg/deg.")
        if err < best_err:
            best, best_err = reading, err
    L.append(f"\nClosest to the paper's two values: **{best}**.\n")

    L.append("## 2. Static pressure in the 400 x 450 mm box (Figs. 6-8)\n")
    L.append(f"{results['static_setup']['particles']} discs, M_lim = 2.5 m g r (the 35-deg repose case), settled. Janssen's curves use the bulk "
             "unit weight measured in the run (particle mass / area below the measured surface), C1 = 2 tan(phi_w)/B, "
             "K0 = 1 - sin(phi_i) with phi_i = 34 deg and with phi_i = the measured repose angle; the third line is "
             "the classification-rule linear pressure rho g (1 - sin psi)(h - z), psi = the measured repose angle. "
             "K(z) = sigma_y / sigma_z with sigma_z(z) from the force balance of the material above z (its weight "
             "less the wall shear above z). Two fillings: all particles released at once from the lattice, and "
             "poured in 4 layers, each settled before the next.\n")
    L.append("![fig6](fig6_static_forces.png)\n")
    L.append("| filling | surface (mm) | DEM bottom (kPa) | Janssen bottom | ratio | DEM side mean | Janssen side | ratio | "
             "ratios with K0 from repose | mean K | mobilised wall friction | bottom share of weight | force balance |")
    L.append("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for fill, s in statics.items():
        L.append(f"| {fill} | {s['surface_height_m'] * 1e3:.0f} | {s['bottom_mean_pa'] / 1e3:.2f} | {s['janssen_bottom_pa'] / 1e3:.2f} | "
                 f"{s['ratio_bottom']:.2f} | {s['side_mean_pa'] / 1e3:.2f} | {s['janssen_side_mean_pa'] / 1e3:.2f} | {s['ratio_side']:.2f} | "
                 f"{s['ratio_bottom_repose']:.2f} / {s['ratio_side_repose']:.2f} | {s['lateral_ratio_K']:.2f} | "
                 f"{s['wall_friction_mobilised']:.2f} | {s['bottom_share_of_weight']:.3f} | {s['force_balance']:.5f} |")
    L.append("\n![fig7](fig7_pressure_profiles.png)\n")
    L.append("![fig8](fig8_mean_pressure.png)\n")
    L.append("![K](fig_k_and_friction.png)\n")

    L.append("## 3. Tilted box (Fig. 9)\n")
    L.append("From the settled box (poured in layers), the walls rotate counter-clockwise about the bottom centre "
             "over 5 s, then hold 1 s; pressures are averaged over the last 0.5 s. The increment is tilted minus a "
             "run of the same procedure with a 0-deg tilt, so both are measured at the same time after settling. "
             "The left wall is the low wall.")
    if "gravity" in tilts:
        for deg, g in sorted(tilts["gravity"].items()):
            w = tilts["walls"].get(deg)
            if w:
                L.append(f" Tilted {deg} deg by rotating gravity instead (walls fixed), the mean increments are "
                         f"{g['low_wall_mean']:.2f} / {g['high_wall_mean']:.2f} / {g['bottom_mean']:.2f} kPa (low wall / "
                         f"high wall / bottom) against {w['low_wall_mean']:.2f} / {w['high_wall_mean']:.2f} / "
                         f"{w['bottom_mean']:.2f} kPa with the walls rotating.")
    L.append("\n")
    L.append("| tilt | method | low wall mean (kPa) | high wall mean | bottom mean |")
    L.append("| --- | --- | --- | --- | --- |")
    for method, by in tilts.items():
        for deg, inc in sorted(by.items(), key=lambda kv: int(kv[0])):
            L.append(f"| {deg} deg | {method} | {inc['low_wall_mean']:.2f} | {inc['high_wall_mean']:.2f} | {inc['bottom_mean']:.2f} |")
    for method in tilts:
        L.append(f"\n![fig9 {method}](fig9_tilt_increments_{method}.png)")
    L.append("")
    L.extend(extra)
    L.append("\n## Readings where the paper is silent\n")
    for reading, sets in readings.items():
        L.append(f"- {reading}: `{' '.join(sets)}`" + (" (default)" if reading == default_reading else ""))
    L.append("- Tilt: walls rotate about the bottom centre; `method = \"gravity\"` rotates gravity instead.")
    L.append("- Radii 3.0-5.0 mm (scenarios/paper/README.md), density 3000 kg/m3, nu = 0.3, K_t/K_n = 2(1-nu)/(2-nu), "
             "tangential damping critical (zeta_t = 1).")
    with open(os.path.join(out, "index.md"), "w") as f:
        f.write("\n".join(L) + "\n")
