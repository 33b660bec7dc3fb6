// The run-time forecast's arithmetic (phases x steps x particles / rate, with a made-up rate) and
// the limits up front (memory, disk, --max-time), in closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <fstream>
#include <string>

#include "errors.h"
#include "run/forecast.h"
#include "run/limits.h"
#include "scenario/scenario.h"
#include "temp_scenario.h"

using namespace oh;

namespace {

ScenarioDef plain(int count, const std::string& extra = "")
{
    const std::string file = writeTempScenario("[particles]\ncount = " + std::to_string(count) + "\n" + extra);
    ScenarioDef s = loadScenario(file, {});
    std::remove(file.c_str());
    return s;
}

std::string messageOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("a settle phase is expected to last a typical share of settle_max, at least settle_min")
{
    ProcedureDef p;
    p.settle_min_s = 0.1, p.settle_max_s = 4.0;
    CHECK(expectedSettleS(p) == doctest::Approx(kTypicalSettleFraction * 4.0));
    p.settle_min_s = 3.9;
    CHECK(expectedSettleS(p) == doctest::Approx(3.9));
    p.settle_min_s = 0, p.settle_max_s = 0;
    CHECK(expectedSettleS(p) == 0);
}

TEST_CASE("forecast: a lattice fill settles, runs on, and measures, all with every particle")
{
    ScenarioDef s;
    s.procedure.run_after_s = 0.5, s.sensors.window_s = 0.2;
    const double dt = 1e-5, rate = 4e6, settle = expectedSettleS(s.procedure);
    const Forecast f = forecastRun(s, 1000, dt, rate, 2e-5);
    REQUIRE(f.phases.size() == 3);
    const double steps = (settle + 0.5 + 0.2) / dt * 1000;
    CHECK(f.particle_steps == doctest::Approx(steps).epsilon(1e-12));
    CHECK(f.wall_s == doctest::Approx(steps * kPackedCostFactorDiscs / rate + 1000 * 2e-5).epsilon(1e-12));
    // The longest: the settle phase to settle_max, at the same rate and start-up.
    const double longest_steps = (s.procedure.settle_max_s + 0.5 + 0.2) / dt * 1000;
    REQUIRE(s.procedure.settle_max_s > settle);
    CHECK(f.wall_longest_s == doctest::Approx(longest_steps * kPackedCostFactorDiscs / rate + 1000 * 2e-5).epsilon(1e-12));
    // Polygons cost their own factor, a mixture its share of each.
    s.shapes.shape = ShapeKind::polygon;
    CHECK(forecastRun(s, 1000, dt, rate, 0).wall_s == doctest::Approx(steps * kPackedCostFactorPolygons / rate).epsilon(1e-12));
    s.shapes.polygon_fraction = 0.25;
    CHECK(packedCostFactor(s.shapes) == doctest::Approx(0.75 * kPackedCostFactorDiscs + 0.25 * kPackedCostFactorPolygons));
}

TEST_CASE("forecast: layers settle one after the other with a growing count; a tilt's ramp adds to the events")
{
    ScenarioDef s;
    s.fill.method = FillMethod::layers, s.fill.layers = 4;
    s.procedure.run_after_s = 1.0, s.sensors.window_s = 0;
    TiltEvent ramp;
    ramp.duration_s = 3.0;
    s.procedure.events = {EventDef{0.5, ramp}};
    const std::vector<ForecastPhase> ph = forecastPhases(s, 800);
    REQUIRE(ph.size() == 6);  // 4 layers, events, window
    for (int k = 0; k < 4; ++k) CHECK(ph[size_t(k)].particles == doctest::Approx(200.0 * (k + 1)));
    CHECK(ph[4].simulated_s == doctest::Approx(0.5 + 3.0 + 1.0));
    const double settle = expectedSettleS(s.procedure);
    // 200 + 400 + 600 + 800 = 2.5 x 800 per settle.
    CHECK(forecastParticleSteps(ph, 1e-4) == doctest::Approx((2.5 * 800 * settle + 4.5 * 800) / 1e-4).epsilon(1e-12));
    // Every layer to settle_max: the longest the procedure can take (simulatedAtMostS, window 0).
    const std::vector<ForecastPhase> longest = forecastPhases(s, 800, s.procedure.settle_max_s);
    double simulated = 0;
    for (const ForecastPhase& p : longest) simulated += p.simulated_s;
    CHECK(simulated == doctest::Approx(simulatedAtMostS(s, 800)).epsilon(1e-12));
}

TEST_CASE("forecast: a pour brings half its particles on average; a discharge into a sink thins the rest")
{
    ScenarioDef s;
    s.fill.method = FillMethod::pour;
    s.pour.flow_kg_m_s = 10;
    const double mass = s.world.material.density_kg_m3 * M_PI * meanSquaredRadius(s.sizes);
    std::vector<ForecastPhase> ph = forecastPhases(s, 1000);
    CHECK(ph[0].simulated_s == doctest::Approx(1000 * mass / 10));
    CHECK(ph[0].particles == doctest::Approx(500));

    ScenarioDef d;
    d.container.sink_below_m = -0.03;
    d.procedure.end = ProcedureEnd::settled;
    d.procedure.events = {EventDef{0.0, RemoveWallEvent{"right"}}};
    ph = forecastPhases(d, 1000);
    REQUIRE(ph.size() == 4);  // settle, events, final settle, window
    const double left = 1000 * (1 - kTypicalDischargedFraction);
    CHECK(ph[1].particles == doctest::Approx(0.5 * (1000 + left)));
    CHECK(ph[2].particles == doctest::Approx(left));
    CHECK(ph[3].particles == doctest::Approx(left));
    d.container.sink_below_m = INFINITY;  // no sink: nobody leaves
    CHECK(forecastPhases(d, 1000)[3].particles == doctest::Approx(1000));
}

TEST_CASE("calibration steps a sample of the scenario's own particles and measures a rate")
{
    const Calibration c = calibrate(plain(200));
    CHECK(c.particles == 200);
    CHECK(c.steps >= 20);
    CHECK(c.time_step_s > 0);
    CHECK(c.particleStepsPerS() == doctest::Approx(200.0 * c.steps / c.wall_s));
    // The start-up cost: the warm-up steps' time beyond as many steady ones, per particle.
    Calibration made_up;
    made_up.particles = 100, made_up.steps = 50, made_up.wall_s = 0.5, made_up.warmup_wall_s = 0.3;
    CHECK(made_up.startupSPerParticle() == doctest::Approx((0.3 - Calibration::kWarmupSteps * 0.01) / 100));
    made_up.warmup_wall_s = 0.01;  // faster than steady steps: no start-up cost, never a negative one
    CHECK(made_up.startupSPerParticle() == 0);
}

TEST_CASE("memory and disk estimates: a cost per particle and per frame")
{
    const ScenarioDef a = plain(200, "[output]\nframe_every = \"0.1 s\"\n"), b = plain(400, "[output]\nframe_every = \"0.1 s\"\n");
    const Footprint fa = footprint(a), fb = footprint(b);
    CHECK(fb.memory_bytes - fa.memory_bytes == doctest::Approx(200 * kMemoryBytesPerParticle));
    const double sim = simulatedAtMostS(a, 200);
    CHECK(fa.frames == int(std::floor(sim / 0.1)) + 2);  // periodic ones and the final one
    const double per_frame = kPageFrameBytesPerParticle + kVtkFrameBytesPerParticle;
    CHECK(fb.disk_bytes - fa.disk_bytes == doctest::Approx(fa.frames * 200 * per_frame));
    const Footprint no_pictures = footprint(plain(200, "[output]\nframe_every = \"0.1 s\"\npictures = false\n"));
    CHECK(fa.disk_bytes - no_pictures.disk_bytes == doctest::Approx(fa.frames * kPictureBytes));
}

TEST_CASE("limits: over the memory available, over output.max_disk_mb, over --max-time: refused with the estimate")
{
    const ScenarioDef s = plain(200, "[output]\nframe_every = \"0.1 s\"\n");
    const Footprint f = footprint(s);
    CHECK(messageOf([&] { refuseOverMemoryOrDisk(s, f, f.memory_bytes * 1.01); }).empty());
    CHECK(messageOf([&] { refuseOverMemoryOrDisk(s, f, NAN); }).empty());  // unknown: no limit
    CHECK(messageOf([&] { refuseOverMemoryOrDisk(s, f, f.memory_bytes * 0.99); }).find("200 particles need about") !=
          std::string::npos);
    ScenarioDef small_disk = s;
    small_disk.output.max_disk_bytes = f.disk_bytes * 0.99;
    CHECK(messageOf([&] { refuseOverMemoryOrDisk(small_disk, f, INFINITY); }).find("output.max_disk_mb") != std::string::npos);
    small_disk.output.max_disk_bytes = f.disk_bytes * 1.01;
    CHECK(messageOf([&] { refuseOverMemoryOrDisk(small_disk, f, INFINITY); }).empty());
    CHECK(messageOf([&] { refuseOverTime(s, 10, 20); }).empty());
    CHECK(messageOf([&] { refuseOverTime(s, 10, 5); }).find("--max-time 5 s: the forecast run time is 10 s") != std::string::npos);
    CHECK(messageOf([&] { preflight(s, 1e-9); }).find("--max-time 1e-09 s") != std::string::npos);
}

TEST_CASE("MemAvailable is read from a meminfo file, in bytes")
{
    const std::string file = writeTempScenario("MemTotal:       16384 kB\nMemFree:  1 kB\nMemAvailable:    2048 kB\n");
    CHECK(memAvailableBytes(file) == doctest::Approx(2048.0 * 1024));
    std::ofstream(file) << "MemTotal: 1 kB\n";
    CHECK(std::isnan(memAvailableBytes(file)));
    std::remove(file.c_str());
}
