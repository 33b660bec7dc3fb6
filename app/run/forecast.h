#pragma once
// The run-time forecast of `orehold check` and `orehold run`: the scenario's phases as simulated
// seconds with a mean particle count each, priced at a rate measured on this machine by a short
// calibration (a sample of the scenario's own particles, one thread).
#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace oh {

/// A settle phase ends on the kinetic-energy criterion, typically after this share of settle_max
/// (the median over the shipped scenarios' runs, tools/forecast_check.py), never before settle_min.
constexpr double kTypicalSettleFraction = 0.25;
/// Share of the particles a removed wall lets go into a sink (paper/repose.toml: 766 of 1200).
constexpr double kTypicalDischargedFraction = 0.6;
/// A settled bed costs this much more per particle-step than the calibration's loose lattice (its
/// contacts), discs and polygons apart: a polygon's contact is a manifold, several times a disc's.
/// Each is the factor before times the median actual/forecast of tools/forecast_check.py's table
/// (README "Run-time forecast against the run", report/forecast-log.md): from 2 for both at b4a0233 (0.73 over the 19 disc
/// scenarios, 2.93 over the 3 polygon ones) to 1.5 and 6; then at 1f81611, after the disc path
/// got faster than the polygon one, 1.19 and 1.21 (quiet 2-core machine) to 1.8 and 7.3; then
/// at 27a61f8, after the polygon pairs got 1.3 times faster, polygons alone by 0.54 to 3.9; then
/// at 3acfb97, after the outlines' boxes sped the packed beds more than the lattice, by 1.28 to 5.0.
constexpr double kPackedCostFactorDiscs = 1.8;
constexpr double kPackedCostFactorPolygons = 5.0;
/// The factor of a scenario's particles: by the share of polygons among them.
double packedCostFactor(const ShapeDef& shapes);

/// One stretch of a run.
struct ForecastPhase {
    std::string name;
    double simulated_s = 0;
    double particles = 0;  ///< mean over the stretch
};

/// How long one settle phase is expected to last, s.
double expectedSettleS(const ProcedureDef& p);

/// A pour lasts as long as its flow takes to bring the n expected particles (0 for other fills).
double pourDurationS(const ScenarioDef& s, int n);

/// From the end of the fill to the end of the events (the last event, the motion) and run_after.
double eventsDurationS(const ScenarioDef& s);

/// The longest the procedure can take: every settle phase to settle_max.
double simulatedAtMostS(const ScenarioDef& s, int n);

/// The phases of a run of s with n particles in all, in order, at their expected durations.
std::vector<ForecastPhase> forecastPhases(const ScenarioDef& s, int n);
/// The same with every settle phase lasting settle_s.
std::vector<ForecastPhase> forecastPhases(const ScenarioDef& s, int n, double settle_s);

/// Sum over the phases of steps times particles, at time step dt_s.
double forecastParticleSteps(const std::vector<ForecastPhase>& phases, double dt_s);

/// The measured cost of stepping a sample of the scenario.
struct Calibration {
    int particles = 0;
    int steps = 0;
    double wall_s = 0;
    double cpu_s = 0;
    double time_step_s = 0;  ///< the sample's World's step (set by its lightest particle)
    double warmup_wall_s = 0;  ///< the first kWarmupSteps: the broadphase's build, the pair list's growth
    double particleStepsPerS() const { return wall_s > 0 ? particles * double(steps) / wall_s : 0; }
    double particleStepsPerCpuS() const { return cpu_s > 0 ? particles * double(steps) / cpu_s : 0; }
    /// What the first steps cost beyond steady ones, per particle, s.
    double startupSPerParticle() const
    {
        return particles > 0 && steps > 0 ? std::max(0.0, warmup_wall_s - kWarmupSteps * wall_s / steps) / particles : 0;
    }
    static constexpr int kWarmupSteps = 10;
};

/// Steps the scenario's first particles (at most a few thousand, laid out as its lattice) on one
/// thread for 0.2 s of wall clock (at least 20 steps, at most 20000).
Calibration calibrate(const ScenarioDef& s);

struct Forecast {
    std::vector<ForecastPhase> phases;
    double time_step_s = 0;
    double particle_steps = 0;
    double wall_s = 0;  ///< particle_steps * packedCostFactor / the rate, plus every particle's start-up
    /// The same with every settle phase running to settle_max: the longest the procedure can take
    /// (simulatedAtMostS) at the forecast's rate. A settle phase's length is what the forecast
    /// cannot foresee (README "Run-time forecast against the run"), so this brackets it.
    double wall_longest_s = 0;
};

/// The forecast for n particles at time step dt_s, a wall-clock rate of particle_steps_per_s and a
/// start-up cost of startup_s per particle (Calibration::startupSPerParticle).
Forecast forecastRun(const ScenarioDef& s, int n, double dt_s, double particle_steps_per_s, double startup_s);

/// CPU seconds of this process so far, all threads.
double processCpuSeconds();

nlohmann::json forecastJson(const Forecast& f, const Calibration& c);

} // namespace oh
