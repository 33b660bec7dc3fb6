// Tilting the hold: turning the walls by +theta under fixed gravity and turning gravity by
// -theta in the hold's frame must be the same load. Checked on the floor's direction, on the
// schedule's rate (the spin of locked discs) and on a settled packing tilted both ways.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "run/runner.h"
#include "run/tilt_schedule.h"
#include "scenario/scenario.h"
#include "small_box.h"
#include "walls.h"

using namespace oh;

TEST_CASE("a tilt by walls and a tilt by gravity load the floor alike (angle and sense)")
{
    const Vec2 g0(0.0, -9.81);
    for (double deg : {5.0, 10.0, 15.0, -12.0}) {
        CAPTURE(deg);
        const double theta = deg * M_PI / 180.0;
        WallDef floor{"bottom", Vec2(-0.2, 0.0), Vec2(0.2, 0.0), {}};
        floor.motion.schedule_time_s = {0.0, 1.0};
        floor.motion.schedule_angle_rad = {0.0, theta};
        const WallState tilted = wallStateAt(floor, 2.0);
        const Vec2 along_tilted = (tilted.b - tilted.a).normalized();
        // The same components of gravity along and across the floor, in each description.
        const Vec2 g = gravityInTiltedHold(g0, theta);
        CHECK(g.norm() == doctest::Approx(9.81).epsilon(1e-14));
        CHECK(g.x() == doctest::Approx(g0.dot(along_tilted)).epsilon(1e-12));
        CHECK(g.y() == doctest::Approx(g0.dot(perp(along_tilted))).epsilon(1e-12));
        // A positive tilt turns the floor counter-clockwise: the load slides towards -x, where
        // the floor is now lower (its left end went down).
        CHECK((tilted.a.y() < 0.0) == (theta > 0.0));
        CHECK((g.x() < 0.0) == (theta > 0.0));
    }
}

TEST_CASE("the tilt schedule's rate is the walls' own: each ramp's slope, 0 outside, the next ramp on a knot")
{
    // 0 -> 10 deg from 1 to 3 s, then down to 4 deg by 4 s.
    TiltSchedule s;
    s.time_s = {1.0, 3.0, 3.0, 4.0};
    s.angle_rad = {0.0, 10 * M_PI / 180, 10 * M_PI / 180, 4 * M_PI / 180};
    WallDef floor{"bottom", Vec2(-0.2, 0.0), Vec2(0.2, 0.0), {}};
    floor.motion.schedule_time_s = s.time_s;
    floor.motion.schedule_angle_rad = s.angle_rad;
    const double up = 5 * M_PI / 180, down = -6 * M_PI / 180;
    for (auto [t, rate] : {std::pair{0.5, 0.0}, {1.0, 0.0}, {1.5, up}, {2.999, up}, {3.0, down}, {3.5, down}, {4.0, 0.0}, {9.0, 0.0}}) {
        CAPTURE(t);
        CHECK(s.rateAt(t) == doctest::Approx(rate).epsilon(1e-12).scale(1.0));
        CHECK(s.rateAt(t) == wallStateAt(floor, t).omega);
    }
}

namespace {

namespace fs = std::filesystem;

/// The small box (200 discs, the paper's cap at 2.5 m g r) settled, then tilted 4 deg over 2 s
/// by `method` and measured 0.1 s after: summary.json. Stopped at stop_at_s and resumed, when finite.
nlohmann::json tiltedSmallBox(const std::string& method, double stop_at_s = INFINITY)
{
    const fs::path dir = fs::temp_directory_path() / fmt::format("orehold_tilt_{}_{}_{}", method, std::isfinite(stop_at_s), getpid());
    fs::remove_all(dir);
    const ScenarioDef sc = loadScenario(kSmallBox, {"expect=[]", "output.vtk=false", "output.frame_every=\"0 s\"",
                                                    "procedure.run_after=\"0.1 s\"", "sensors.window=\"0.1 s\"",
                                                    fmt::format("procedure.events=[{{type=\"tilt\", angle=\"4 deg\", "
                                                                "duration=\"2 s\", method=\"{}\"}}]", method)});
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    opt.threads = 1;
    opt.stop_at_s = stop_at_s;
    REQUIRE(Runner(sc, opt).run() == (std::isfinite(stop_at_s) ? 130 : 0));
    if (std::isfinite(stop_at_s)) {
        opt.stop_at_s = INFINITY;
        REQUIRE(Runner::resume(sc, opt).run() == 0);
    }
    nlohmann::json s = nlohmann::json::parse(slurp(dir / "summary.json"));
    s["particles_csv"] = slurp(dir / "particles.csv");
    fs::remove_all(dir);
    return s;
}

double normalForce(const nlohmann::json& s, const char* wall)
{
    for (const auto& w : s["results"]["walls"])
        if (w["name"] == wall) return w["normal_force_n_m"].get<double>();
    FAIL("no wall " << wall);
    return 0;
}

} // namespace

TEST_CASE("a slow tilt by walls and by gravity give the same wall pressures, and resumed mid-tilt the same bits"
          * doctest::test_suite("slow"))
{
    // Normal forces act across each wall, so they are the same numbers in the container's frame.
    // With locked discs still in space while the walls turn, every wall contact of a locked disc
    // slips by the tilt angle times its radius and mobilises the walls' friction: measured, by
    // walls against by gravity, floor -9 %, low (left) wall -19 %, high wall -23 % (-14 %, -13 %,
    // -21 % with the spin's sign flipped). Turning with the walls: -1.5 %, +1.0 %, -2.5 %, what is
    // left being mostly the jolts of the walls starting and stopping at 2 deg/s (README, "Tilt").
    const nlohmann::json walls = tiltedSmallBox("walls"), gravity = tiltedSmallBox("gravity");
    for (const char* wall : {"bottom", "left", "right"}) {
        const double w = normalForce(walls, wall), g = normalForce(gravity, wall);
        INFO(wall << ": by walls " << w << " N/m, by gravity " << g << " N/m");
        CHECK(std::abs(w / g - 1) < 0.05);
    }
    // The same run stopped halfway through the tilt and resumed: the locked spin follows from the
    // schedule at the resumed time.
    const double mid = walls["timings"]["simulated_s"].get<double>() - 0.2 - 1.0;
    CHECK(tiltedSmallBox("walls", mid)["particles_csv"] == walls["particles_csv"]);
}
