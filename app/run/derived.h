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

} // namespace oh
