"""Analysis of the paper's experiments from orehold run folders: repose statistics, Janssen's
curves, the lateral stress ratio and mobilised wall friction by depth, tilt increments.

Every function takes run folders (summary.json, walls.csv, particles.csv) and returns plain
numbers, so the report (tools/reproduce-paper) only arranges them."""
import csv
import json
import math
import os


def summary(run):
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)


def wall_bins(run):
    """{wall name: [dict(centre_m, normal_pa, shear_pa, contacts)]} from walls.csv."""
    out = {}
    with open(os.path.join(run, "walls.csv")) as f:
        for row in csv.DictReader(f):
            out.setdefault(row["wall"], []).append({k: float(row[k]) for k in ("centre_m", "normal_pa", "shear_pa", "contacts")})
    return out


def particles(run):
    with open(os.path.join(run, "particles.csv")) as f:
        return [(float(r["y_m"]), float(r["mass_kg_m"])) for r in csv.DictReader(f)]


def mean_se(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    m = sum(values) / n
    if n == 1:
        return m, float("nan")
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def linear_fit(xs, ys):
    """Slope and intercept of the least-squares line."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    slope = sxy / sxx if sxx > 0 else float("nan")
    return slope, my - slope * mx


def weighted_slope(xs, means, ses):
    """Slope of the weighted least-squares line (weights 1/SE^2) and its standard error."""
    w = [1.0 / s ** 2 if s and math.isfinite(s) and s > 0 else 0.0 for s in ses]
    sw = sum(w)
    if sw == 0 or len(xs) < 2:
        return float("nan"), float("nan")
    mx = sum(wi * x for wi, x in zip(w, xs)) / sw
    my = sum(wi * y for wi, y in zip(w, means)) / sw
    sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
    slope = sum(wi * (x - mx) * (y - my) for wi, x, y in zip(w, xs, means)) / sxx
    return slope, math.sqrt(1.0 / sxx)


def differ(m1, se1, m2, se2):
    """The report's rule for two means from random packings: they differ when they lie more than
    2 standard errors of their difference apart, sqrt(se1^2 + se2^2); otherwise a tie. Returns
    (m1 - m2, its SE, True where they differ); no SE (one seed) never decides."""
    se = math.hypot(se1, se2)
    return m1 - m2, se, bool(math.isfinite(se) and abs(m1 - m2) > 2.0 * se)


def interpolate_x(curve, y):
    """x at which the curve [(x, y)] reaches y, piecewise linear; None outside the curve's range."""
    for (x0, y0), (x1, y1) in zip(curve, curve[1:]):
        if min(y0, y1) <= y <= max(y0, y1) and y1 != y0:
            return x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return None


def sd(values):
    """The per-seed scatter: sample standard deviation (nan below two values)."""
    values = [v for v in values if v is not None and math.isfinite(v)]
    m, se = mean_se(values)
    return se * math.sqrt(len(values)) if len(values) > 1 else float("nan")


def janssen_sigma_z(gamma, c1, k0, z):
    """Janssen's vertical stress at depth z (Pa): gamma/(C1 K0) (1 - exp(-C1 K0 z))."""
    a = c1 * k0
    if a < 1e-12:  # no wall friction mobilised (or no lateral stress): the weight alone, gamma z
        return gamma * max(z, 0.0)
    return gamma / a * (1.0 - math.exp(-a * max(z, 0.0)))


def ratio(a, b):
    """a / b, nan where b is 0 (a wall that carries nothing, in a small or locked box)."""
    return a / b if b != 0 else float("nan")


def static_analysis(run, repose_deg):
    """DEM pressures of a settled box next to Janssen (K0 from the particle friction phi_i and
    from the repose angle) and the classification-rule line; K(z) and the mobilised wall friction
    by depth. The friction angles, the box width and the thickness are the run's own."""
    s = summary(run)
    sc = s["scenario"]
    phi_w_deg, phi_i_deg = sc["contact"]["friction_wall_deg"], sc["contact"]["friction_particle_deg"]
    width_m, thickness_m = sc["container"]["width_m"], sc["sensors"]["thickness_m"]
    r = s["results"]
    g = s["scenario"]["gravity_m_s2"]
    h = r["surface_height_m"]
    gamma = r["bulk_density_kg_m3"] * g
    c1 = 2.0 * math.tan(math.radians(phi_w_deg)) / width_m
    k0 = 1.0 - math.sin(math.radians(phi_i_deg))
    k0_repose = 1.0 - math.sin(math.radians(repose_deg))
    bins = wall_bins(run)
    bottom = bins["bottom"]
    # Side walls: bins below the surface, by height above the bottom; left and right averaged.
    left, right = bins["left"], bins["right"]
    side = []
    for a, b in zip(left, right):
        y = a["centre_m"]
        if y < h:
            side.append({"y": y, "z": h - y, "normal_pa": 0.5 * (a["normal_pa"] + b["normal_pa"]),
                         "shear_pa": 0.5 * (a["shear_pa"] + b["shear_pa"])})
    bin_m = left[1]["centre_m"] - left[0]["centre_m"] if len(left) > 1 else h
    # sigma_z(y) from the force balance of the material above y: weight minus the walls' shear.
    parts = particles(run)
    for b in side:
        above = sum(m for (py, m) in parts if py > b["y"]) * g
        shear_above = sum(-0.5 * (a["shear_pa"] + c["shear_pa"]) * bin_m * thickness_m * 2
                          for a, c in zip(left, right) if a["centre_m"] > b["y"])
        b["sigma_z_pa"] = (above - shear_above) / (width_m * thickness_m)
        b["K"] = b["normal_pa"] / b["sigma_z_pa"] if b["sigma_z_pa"] > 0 else float("nan")
        b["mobilised"] = abs(b["shear_pa"]) / (math.tan(math.radians(phi_w_deg)) * b["normal_pa"]) if b["normal_pa"] > 0 else float("nan")
        b["janssen_side_pa"] = k0 * janssen_sigma_z(gamma, c1, k0, b["z"])
        b["janssen_side_repose_pa"] = k0_repose * janssen_sigma_z(gamma, c1, k0_repose, b["z"])
        b["rule_side_pa"] = gamma * (1.0 - math.sin(math.radians(repose_deg))) * b["z"]
    bottom_dem = sum(b["normal_pa"] for b in bottom) / len(bottom)
    side_dem = sum(b["normal_pa"] for b in side) / len(side)
    bottom_j = janssen_sigma_z(gamma, c1, k0, h)
    side_j = sum(b["janssen_side_pa"] for b in side) / len(side)
    bottom_jr = janssen_sigma_z(gamma, c1, k0_repose, h)
    side_jr = sum(b["janssen_side_repose_pa"] for b in side) / len(side)
    finite = lambda xs: [x for x in xs if math.isfinite(x)]
    k_meas = sum(finite([b["K"] for b in side])) / max(1, len(finite([b["K"] for b in side])))
    mobilised = sum(finite([b["mobilised"] for b in side])) / max(1, len(finite([b["mobilised"] for b in side])))
    # Janssen's formula itself, tested: the K and the wall friction it assumes replaced by the
    # ones this run mobilised (K = sigma_y / sigma_z, mu_w = tan(phi_w) x the mobilised fraction).
    c1_meas = 2.0 * mobilised * math.tan(math.radians(phi_w_deg)) / width_m
    for b in side:
        b["janssen_side_measured_pa"] = k_meas * janssen_sigma_z(gamma, c1_meas, k_meas, b["z"])
    side_jm = sum(b["janssen_side_measured_pa"] for b in side) / len(side)
    rms_jm = math.sqrt(sum((b["janssen_side_measured_pa"] - b["normal_pa"]) ** 2 for b in side) / len(side))
    weight = r["weight_n_m"]
    walls = {w["name"]: w for w in r["walls"]}
    return {
        "surface_height_m": h, "bulk_unit_weight_n_m3": gamma, "c1_per_m": c1, "k0": k0, "k0_repose": k0_repose,
        "bottom_mean_pa": bottom_dem, "side_mean_pa": side_dem,
        "janssen_bottom_pa": bottom_j, "janssen_side_mean_pa": side_j,
        "janssen_bottom_repose_pa": bottom_jr, "janssen_side_mean_repose_pa": side_jr,
        "hydrostatic_bottom_pa": gamma * h,
        "ratio_bottom": ratio(bottom_dem, bottom_j), "ratio_side": ratio(side_dem, side_j),
        "ratio_bottom_repose": ratio(bottom_dem, bottom_jr), "ratio_side_repose": ratio(side_dem, side_jr),
        "lateral_ratio_K": k_meas, "wall_friction_mobilised": mobilised,
        "ratio_bottom_measured": ratio(bottom_dem, janssen_sigma_z(gamma, c1_meas, k_meas, h)),
        "ratio_side_measured": ratio(side_dem, side_jm), "side_rms_error_measured": ratio(rms_jm, side_dem),
        "force_balance": r["force_balance"],
        "bottom_share_of_weight": walls["bottom"]["normal_force_n_m"] / weight,
        "side_profile": side, "bottom_profile": bottom,
    }


def mean_profile(profiles):
    """Per bin over the seeds: [(centre, mean, SE, n)] from each seed's [(centre, value)]; a bin
    counts the seeds that have it (a side bin can lie below one seed's surface, above another's)."""
    by_bin = {}
    for rows in profiles:
        for centre, value in rows:
            by_bin.setdefault(round(centre, 9), []).append(value)
    return [(c, *mean_se(v), len(v)) for c, v in sorted(by_bin.items())]


def tilt_increments(tilted_run, upright_run, surface_h):
    """Tilted minus upright pressure (kPa) per bin on the low (left), high (right) wall and the
    bottom, and their means over the bins below the surface."""
    t, u = wall_bins(tilted_run), wall_bins(upright_run)
    out = {}
    for wall, key in (("left", "low_wall"), ("right", "high_wall"), ("bottom", "bottom")):
        rows = []
        for a, b in zip(t[wall], u[wall]):
            if wall != "bottom" and a["centre_m"] > surface_h:
                continue
            rows.append((a["centre_m"], (a["normal_pa"] - b["normal_pa"]) / 1e3))
        out[key] = rows
        out[key + "_mean"] = sum(d for _, d in rows) / len(rows)
    return out
