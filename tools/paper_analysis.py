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


def janssen_sigma_z(gamma, c1, k0, z):
    """Janssen's vertical stress at depth z (Pa): gamma/(C1 K0) (1 - exp(-C1 K0 z))."""
    return gamma / (c1 * k0) * (1.0 - math.exp(-c1 * k0 * max(z, 0.0)))


def static_analysis(run, phi_w_deg, phi_i_deg, repose_deg, width_m, thickness_m=1.0):
    """DEM pressures of a settled box next to Janssen (K0 from phi_i and from the repose angle)
    and the classification-rule line; K(z) and the mobilised wall friction by depth."""
    s = summary(run)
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
    weight = r["weight_n_m"]
    walls = {w["name"]: w for w in r["walls"]}
    return {
        "surface_height_m": h, "bulk_unit_weight_n_m3": gamma, "c1_per_m": c1, "k0": k0, "k0_repose": k0_repose,
        "bottom_mean_pa": bottom_dem, "side_mean_pa": side_dem,
        "janssen_bottom_pa": bottom_j, "janssen_side_mean_pa": side_j,
        "janssen_bottom_repose_pa": bottom_jr, "janssen_side_mean_repose_pa": side_jr,
        "hydrostatic_bottom_pa": gamma * h,
        "ratio_bottom": bottom_dem / bottom_j, "ratio_side": side_dem / side_j,
        "ratio_bottom_repose": bottom_dem / bottom_jr, "ratio_side_repose": side_dem / side_jr,
        "lateral_ratio_K": sum(finite([b["K"] for b in side])) / max(1, len(finite([b["K"] for b in side]))),
        "wall_friction_mobilised": sum(finite([b["mobilised"] for b in side])) / max(1, len(finite([b["mobilised"] for b in side]))),
        "force_balance": r["force_balance"],
        "bottom_share_of_weight": walls["bottom"]["normal_force_n_m"] / weight,
        "side_profile": side, "bottom_profile": bottom,
    }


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
