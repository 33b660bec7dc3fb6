#include "run/forecast.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "run/settle_record.h"
#include "scenario/scenario.h"
#include "world.h"

namespace oh {
namespace {

/// The calibration's sample: enough particles for the contact stage's real cost, few enough for
/// a fraction of a second.
constexpr int kCalibrationParticles = 3000;
constexpr int kCalibrationSteps = 20000;  // a small sample runs more steps in the time
constexpr double kCalibrationWallS = 0.2;

double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

} // namespace

double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double expectedSettleS(const ProcedureDef& p)
{
    return std::min(p.settle_max_s, std::max(p.settle_min_s, kTypicalSettleFraction * p.settle_max_s));
}

double pourDurationS(const ScenarioDef& s, int n)
{
    if (s.fill.method != FillMethod::pour) return 0.0;
    const double mean_mass = s.world.material.density_kg_m3 * M_PI * meanSquaredRadius(s.sizes);
    return s.pour.flow_kg_m_s > 0 ? n * mean_mass / s.pour.flow_kg_m_s : n / s.pour.particle_rate_per_s;
}

double eventsDurationS(const ScenarioDef& s)
{
    double end = 0;
    for (const EventDef& e : s.procedure.events) end = std::max(end, e.endS());
    if (s.motion.active) end = std::max(end, s.motion.duration_s);
    return end + s.procedure.run_after_s;
}

double simulatedAtMostS(const ScenarioDef& s, int n)
{
    const int settles = (s.fill.method == FillMethod::layers ? std::min(s.fill.layers, n) : 1) + (s.procedure.end == ProcedureEnd::settled);
    return settles * s.procedure.settle_max_s + pourDurationS(s, n) + eventsDurationS(s) + s.sensors.window_s;
}

std::vector<ForecastPhase> forecastPhases(const ScenarioDef& s, int n)
{
    return forecastPhases(s, n, expectedSettleS(s.procedure));
}

std::vector<ForecastPhase> forecastPhases(const ScenarioDef& s, int n, double settle)
{
    std::vector<ForecastPhase> out;
    if (!s.procedure.start_from.empty()) {
        // Begins where another run's fill ended (fill_state.bin): no fill to price.
    } else if (s.fill.method == FillMethod::layers) {
        const int layers = std::min(s.fill.layers, n);
        for (int k = 1; k <= layers; ++k) out.push_back({settlePhaseName(k), settle, double(n) * k / layers});
    } else if (s.fill.method == FillMethod::pour) {
        out.push_back({"pour", pourDurationS(s, n), 0.5 * n});  // the count grows at a steady flow
        out.push_back({settlePhaseName(0), settle, double(n)});
    } else {
        out.push_back({settlePhaseName(0), settle, double(n)});
    }
    // A wall removed above a sink lets particles go: their count falls through the events.
    bool discharge = false;
    for (const EventDef& e : s.procedure.events) discharge |= e.removal() && std::isfinite(s.container.sink_below_m);
    const double left = discharge ? (1.0 - kTypicalDischargedFraction) * n : double(n);
    out.push_back({"events", eventsDurationS(s), 0.5 * (n + left)});
    if (s.procedure.end == ProcedureEnd::settled) out.push_back({settlePhaseName(-1), settle, left});
    out.push_back({"window", s.sensors.window_s, left});
    return out;
}

double packedCostFactor(const ShapeDef& shapes)
{
    const double polygons = shapes.shape == ShapeKind::polygon ? shapes.polygon_fraction : 0.0;
    return kPackedCostFactorDiscs + polygons * (kPackedCostFactorPolygons - kPackedCostFactorDiscs);
}

double forecastParticleSteps(const std::vector<ForecastPhase>& phases, double dt_s)
{
    double sum = 0;
    for (const ForecastPhase& p : phases) sum += p.simulated_s / dt_s * p.particles;
    return sum;
}

Calibration calibrate(const ScenarioDef& s)
{
    ScenarioDef sample = s;
    sample.fill.method = FillMethod::lattice;
    sample.fill.count = std::min(scenarioParticleCount(s), kCalibrationParticles);
    WorldDef def = s.world;
    def.threads = 1;
    def.energy_balance = s.output.energy;
    World w(def, scenarioParticles(sample), containerWalls(sample));
    Calibration c;
    const double warm0 = wallNow();
    for (int k = 0; k < Calibration::kWarmupSteps; ++k) w.step();
    c.warmup_wall_s = wallNow() - warm0;
    c.particles = int(w.particles().size());
    c.time_step_s = w.timeStep();
    const double wall0 = wallNow(), cpu0 = processCpuSeconds();
    while (c.steps < kCalibrationSteps && (c.steps < 20 || wallNow() - wall0 < kCalibrationWallS)) {
        w.step();
        ++c.steps;
    }
    c.wall_s = wallNow() - wall0;
    c.cpu_s = processCpuSeconds() - cpu0;
    return c;
}

Forecast forecastRun(const ScenarioDef& s, int n, double dt_s, double particle_steps_per_s, double startup_s)
{
    Forecast f;
    f.phases = forecastPhases(s, n);
    f.time_step_s = dt_s;
    f.particle_steps = forecastParticleSteps(f.phases, dt_s);
    const auto wall = [&](double particle_steps) { return particle_steps * packedCostFactor(s.shapes) / particle_steps_per_s + n * startup_s; };
    f.wall_s = wall(f.particle_steps);
    f.wall_longest_s = wall(forecastParticleSteps(forecastPhases(s, n, s.procedure.settle_max_s), dt_s));
    return f;
}

nlohmann::json forecastJson(const Forecast& f, const Calibration& c)
{
    nlohmann::json phases = nlohmann::json::array();
    for (const ForecastPhase& p : f.phases)
        phases.push_back({{"phase", p.name}, {"simulated_s", p.simulated_s}, {"particles", p.particles}});
    return {
        {"forecast_wall_s", f.wall_s},
        {"forecast_wall_longest_s", f.wall_longest_s},
        {"particle_steps", f.particle_steps},
        {"time_step_s", f.time_step_s},
        {"phases", phases},
        {"calibration", {{"particles", c.particles}, {"steps", c.steps}, {"wall_s", c.wall_s}, {"cpu_s", c.cpu_s},
                         {"warmup_wall_s", c.warmup_wall_s}, {"startup_s_per_particle", c.startupSPerParticle()},
                         {"particle_steps_per_s", c.particleStepsPerS()},
                         {"particle_steps_per_cpu_s", c.particleStepsPerCpuS()}}},
    };
}

} // namespace oh
