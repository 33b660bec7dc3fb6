"""tools/paper_analysis.py with known answers: mean, standard error and SD; the weighted slope
and its standard error; Janssen's sigma_z at its two limits; the tilt increments of made-up
wall bins (tilted minus upright, only the bins below the surface on the side walls); the 2-SE
rule that tells two means apart; the inverse interpolation of the equivalent M_lim."""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(sys.argv[1], "tools"))
import paper_analysis as pa  # noqa: E402

fails = []


def near(what, got, want, tol):
    if not abs(got - want) <= tol:
        fails.append(f"{what}: {got} (want {want} +- {tol})")


m, se = pa.mean_se([1.0, 2.0, 3.0, 4.0])
near("mean", m, 2.5, 1e-12)
near("SE", se, math.sqrt((2.25 + 0.25 + 0.25 + 2.25) / 3 / 4), 1e-12)
near("SD", pa.sd([1.0, 2.0, 3.0, 4.0]), math.sqrt(5.0 / 3.0), 1e-12)
if not math.isnan(pa.mean_se([7.0])[1]) or not math.isnan(pa.sd([7.0])):
    fails.append("one value has no SE and no SD")

# A line 2 x + 1 through points of equal SE: slope 2; SE of the slope sqrt(se^2 / Sxx).
xs = [10, 20, 30, 40]
slope, se = pa.weighted_slope(xs, [2 * x + 1 for x in xs], [0.5] * 4)
near("slope", slope, 2.0, 1e-12)
near("slope SE", se, math.sqrt(0.25 / 500.0), 1e-12)
# An outlier with a huge SE barely moves the weighted slope.
slope, _ = pa.weighted_slope(xs + [50], [2 * x + 1 for x in xs] + [1000.0], [0.5] * 4 + [1e6])
near("weighted slope ignores an uncertain point", slope, 2.0, 1e-6)
if not math.isnan(pa.weighted_slope(xs, xs, [float("nan")] * 4)[0]):
    fails.append("no finite SE: no weighted slope")

# Janssen: gamma z near the surface, gamma / (C1 K) deep down.
gamma, c1, k = 2e4, 3.0, 0.4
near("Janssen at small depth", pa.janssen_sigma_z(gamma, c1, k, 1e-6), gamma * 1e-6, gamma * 1e-6 * 1e-5)
near("Janssen deep", pa.janssen_sigma_z(gamma, c1, k, 100.0), gamma / (c1 * k), 1e-6)
near("Janssen without wall friction", pa.janssen_sigma_z(gamma, 0.0, k, 0.5), gamma * 0.5, 1e-9)
near("Janssen above the surface", pa.janssen_sigma_z(gamma, c1, k, -1.0), 0.0, 0.0)

# Two means differ beyond 2 SE of their difference: 3 - 0 against SE hypot(1, 1) = 1.414 (2 SE 2.83).
diff, se, differs = pa.differ(3.0, 1.0, 0.0, 1.0)
near("difference", diff, 3.0, 1e-12)
near("SE of the difference", se, math.sqrt(2.0), 1e-12)
if not differs or pa.differ(2.8, 1.0, 0.0, 1.0)[2] or pa.differ(5.0, float("nan"), 0.0, 1.0)[2]:
    fails.append("differ: 3 vs 0 at SE 1 each differ; 2.8 vs 0 tie; no SE never decides")
# The curve (0, 10) (1, 30) (2, 40): 35 at x = 1.5, 20 at 0.5; 45 is off the curve.
curve = [(0.0, 10.0), (1.0, 30.0), (2.0, 40.0)]
near("interpolate on the second piece", pa.interpolate_x(curve, 35.0), 1.5, 1e-12)
near("interpolate on the first piece", pa.interpolate_x(curve, 20.0), 0.5, 1e-12)
if pa.interpolate_x(curve, 45.0) is not None or pa.interpolate_x(curve, 5.0) is not None:
    fails.append("interpolate_x outside the curve gives None")

# Tilt increments from two made-up walls.csv files.
with tempfile.TemporaryDirectory() as d:
    def walls(name, left, right, bottom):
        os.makedirs(os.path.join(d, name))
        with open(os.path.join(d, name, "walls.csv"), "w") as f:
            f.write("wall,bin,centre_m,normal_pa,shear_pa,contacts\n")
            for wall, vals in (("left", left), ("right", right), ("bottom", bottom)):
                for b, v in enumerate(vals):
                    f.write(f"{wall},{b},{0.1 * b + 0.05},{v},0,1\n")
        return os.path.join(d, name)
    up = walls("up", [1000, 800, 600, 0], [1000, 800, 600, 0], [2000, 2000])
    tilted = walls("tilted", [1500, 1300, 1100, 9000], [700, 500, 300, 9000], [1800, 2200])
    inc = pa.tilt_increments(tilted, up, 0.3)  # the fourth bins (centre 0.35 m) lie above the surface
    near("low wall increment", inc["low_wall_mean"], 0.5, 1e-12)
    near("high wall increment", inc["high_wall_mean"], -0.3, 1e-12)
    near("bottom increment", inc["bottom_mean"], 0.0, 1e-12)
    if len(inc["low_wall"]) != 3:
        fails.append(f"side bins below the surface: {len(inc['low_wall'])} (want 3)")

# The mean profile over seeds: a bin only one seed has counts that seed alone.
prof = pa.mean_profile([[(0.05, 1.0), (0.15, 2.0)], [(0.05, 3.0)]])
if [(round(c, 9), n) for c, _, _, n in prof] != [(0.05, 2), (0.15, 1)]:
    fails.append(f"mean_profile bins and counts: {prof}")
near("mean profile's mean", prof[0][1], 2.0, 1e-12)
near("mean profile's SE", prof[0][2], 1.0, 1e-12)
if not math.isnan(prof[1][2]):
    fails.append("a bin of one seed has no SE")

if fails:
    print("\n".join("FAIL: " + f for f in fails))
    sys.exit(1)
print("paper_analysis ok")
