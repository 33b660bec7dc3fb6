#pragma once
// Numbers derived from a scenario and its World, shown by `orehold check` and kept in
// summary.json: masses, stiffnesses, damping, time steps, an estimate of the run's cost.
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "world.h"

namespace oh {

/// Particle-steps per second assumed for run-time estimates (tools/bench_settled_box, 1 core).
constexpr double kEstimatedParticleStepsPerS = 2.0e7;

nlohmann::json derivedJson(const ScenarioDef& s, const World& w);

/// Height of the free surface: the mean over columns (one largest diameter wide) of the highest
/// particle top in each column, between x0 and x1. NaN when no particle lies there.
double surfaceHeight(const World& w, double x0, double x1, double column_m);

/// A line fitted to the free surface of a heap: the top of each column (one largest diameter
/// wide) between the first and last column holding particles, leaving out `trim` of that extent
/// at each end (the crest at the wall and the toe). Least squares; the angle's standard error
/// follows from the slope's. With fewer than 3 columns left the angle is 0 (a run-out heap).
struct SurfaceFit {
    double angle_deg = NAN;     ///< > 0: the surface falls towards +x
    double angle_se_deg = NAN;  ///< standard error of the fitted angle
    double residual_m = NAN;    ///< rms distance of the column tops from the line
    int columns = 0;            ///< columns used in the fit
    double x0_m = NAN, x1_m = NAN;
};

SurfaceFit fitSurface(const World& w, double column_m, double trim);

} // namespace oh
