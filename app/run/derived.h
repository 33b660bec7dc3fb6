#pragma once
// Numbers derived from a scenario and its World, shown by `orehold check` and kept in
// summary.json: masses, stiffnesses, damping, time steps, the longest the procedure can take.
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "world.h"

namespace oh {

nlohmann::json derivedJson(const ScenarioDef& s, const World& w);

/// The highest particle top in each of n columns of width `column` from x0 (-inf where empty),
/// for particles at `pos` (in whatever frame the caller holds them).
std::vector<double> columnTops(const std::vector<Vec2>& pos, const std::vector<double>& radius, double x0,
                               double column, int n);
/// The same for the particles where they are.
std::vector<double> columnTops(const Particles& p, double x0, double column, int n);

/// Height of the free surface: the mean over columns (one largest diameter wide) of the highest
/// particle top in each column, between x0 and x1. NaN when no particle lies there.
double surfaceHeight(const World& w, double x0, double x1, double column_m);

/// A least-squares line through points on the free surface of a heap. The angle's standard error
/// follows from the slope's. With fewer than 3 points the angle is 0 (a run-out heap).
struct SurfaceFit {
    double angle_deg = NAN;     ///< > 0: the surface falls towards +x
    double angle_se_deg = NAN;  ///< standard error of the fitted angle
    double residual_m = NAN;    ///< rms distance of the points from the line
    double r_squared = NAN;     ///< share of the points' height variance the line explains
    int columns = 0;            ///< points used in the fit
    double x0_m = NAN, x1_m = NAN;
};

/// The line through (x, y) points (x0_m, x1_m left unset).
SurfaceFit fitLine(const std::vector<std::pair<double, double>>& pts);

/// Column tops: the top of each column (one largest diameter wide) between the first and last
/// column holding particles, leaving out `trim` of that extent at each end (the crest at the wall
/// and the toe).
SurfaceFit fitSurface(const Particles& p, double column_m, double trim);

/// Sampled flank, as in the Lethe and Ai et al. (2011) sandpile comparisons: at abscissae one
/// diameter apart over the same trimmed extent, the highest particle top among the particles
/// whose centre lies within one diameter of it.
SurfaceFit fitSurfaceSampled(const Particles& p, double diameter_m, double trim);

} // namespace oh
