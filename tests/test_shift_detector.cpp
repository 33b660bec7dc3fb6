// The shift detector: on synthetic signals (no onset, an onset at a known time, a spike shorter
// than the sustain time), on synthetic particles in a turning container, and in a run where a
// square on a tilting floor starts to slide at atan(mu), resumed from a checkpoint alike, and the
// same square in a rolling hold, solved in either frame.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "errors.h"
#include "run/runner.h"
#include "run/shift_detector.h"
#include "scenario/scenario.h"
#include "run_results.h"
#include "small_box.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

constexpr double kDt = 0.005;  // sample spacing, s
constexpr double kThreshold = 0.05, kSustain = 0.2;

/// Feeds `signal(t)` sampled every kDt from 0 to t_end; the container turns at 1 deg/s.
template <class F>
SustainedOnset feed(F signal, double t_end)
{
    SustainedOnset o;
    for (int k = 0; k * kDt <= t_end; ++k) o.add(k * kDt, signal(k * kDt), k * kDt * 1.0, kThreshold, kSustain);
    return o;
}

} // namespace

TEST_CASE("shift onset on synthetic signals: none, a step at a known time, a spike shorter than the sustain time")
{
    // Noise below the threshold: no onset.
    const SustainedOnset none = feed([](double t) { return 0.045 * std::abs(std::sin(37 * t)); }, 10.0);
    CHECK_FALSE(none.found());
    CHECK(std::isnan(none.onset_deg));
    // A step at t_on: the onset is the first sample at or after it, within one sample.
    const double t_on = 3.21234;
    const SustainedOnset step = feed([&](double t) { return t >= t_on ? 0.3 : 0.01; }, 10.0);
    REQUIRE(step.found());
    CHECK(step.onset_s >= t_on);
    CHECK(step.onset_s < t_on + kDt);
    CHECK(step.onset_deg == doctest::Approx(step.onset_s * 1.0).epsilon(1e-12));
    // A spike of 0.15 s (< sustain) at 2 s is not an onset; the later step still is, at its start.
    const SustainedOnset spike = feed([&](double t) { return (t >= 2.0 && t < 2.15) || t >= t_on ? 0.3 : 0.0; }, 10.0);
    REQUIRE(spike.found());
    CHECK(spike.onset_s >= t_on);
    CHECK(spike.onset_s < t_on + kDt);
    // A spike alone, just shorter than the sustain time, and one just as long.
    CHECK_FALSE(feed([](double t) { return t >= 2.0 && t < 2.0 + kSustain - kDt / 2 ? 1.0 : 0.0; }, 10.0).found());
    CHECK(feed([](double t) { return t >= 2.0 && t < 2.0 + kSustain + kDt / 2 ? 1.0 : 0.0; }, 10.0).found());
}

TEST_CASE("moved mass: weighted by mass, relative to the container's rigid motion, and a particle taken out counts as moved")
{
    const std::vector<Vec2> ref = {Vec2(0.1, 0.0), Vec2(0.3, 0.0)};
    const std::vector<double> mass = {1.0, 3.0};
    ContainerPose still;
    CHECK(movedMass(ref, {Vec2(0.1, 0.0), Vec2(0.31, 0.0)}, mass, still, 0.005) == 3.0);
    CHECK(movedMass(ref, {Vec2(0.11, 0.0), Vec2(0.3, 0.0)}, mass, still, 0.005) == 1.0);
    CHECK(movedMass(ref, {Vec2(0.104, 0.0), Vec2(0.3, 0.0)}, mass, still, 0.005) == 0.0);
    // Turned 30 deg about (0.2, 0) and carried 1 m along x with the container: nothing moved.
    ContainerPose turned;
    turned.pivot_ref = Vec2(0.2, 0.0);
    turned.pivot_now = Vec2(1.2, 0.0);
    turned.angle_rad = M_PI / 6;
    std::vector<Vec2> now;
    for (const Vec2& x : ref) {
        const Vec2 d = x - turned.pivot_ref;
        now.push_back(turned.pivot_now + Vec2(std::cos(M_PI / 6) * d.x() - std::sin(M_PI / 6) * d.y(),
                                              std::sin(M_PI / 6) * d.x() + std::cos(M_PI / 6) * d.y()));
    }
    CHECK(movedMass(ref, now, mass, turned, 1e-9) == 0.0);
    CHECK((turned.toReference(now[1]) - ref[1]).norm() < 1e-15);

    // The heavy one leaves (a sink): 3 of 4 kg/m moved, the other still in place.
    ShiftCriterion c;
    c.sustain_s = 0;
    ShiftDetector d(c);
    d.start(0.0, ref, {4e-3, 4e-3}, mass, still);
    d.remove({0, 1}, mass);
    CHECK(d.sample(0.0, 0.0, {ref[0]}, {mass[0]}, still));
    CHECK(d.movedFraction() == doctest::Approx(0.75));
}


TEST_CASE("the detector's saved state loads for as many particles as it holds positions, and only then")
{
    const std::vector<Vec2> ref = {Vec2(0.1, 0.0), Vec2(0.3, 0.0), Vec2(0.5, 0.0)};
    const auto saved = [](const ShiftDetector& d) {
        std::stringstream s;
        d.save(s);
        return s.str();
    };
    const auto loads = [](const std::string& bytes, size_t particles) {
        std::stringstream in(bytes);
        ShiftDetector d;
        try {
            d.load(in, "ckpt", bytes.size(), particles);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    ShiftDetector started;
    started.start(0.0, ref, {4e-3, 4e-3, 4e-3}, {1.0, 1.0, 1.0}, ContainerPose{});
    CHECK(loads(saved(started), 3) == "loaded");
    // Fewer particles than positions: remove() would read past the sink's flags.
    CHECK(loads(saved(started), 2) == "ckpt: shift detector: 3 reference positions for 2 particles (started)");
    CHECK(loads(saved(ShiftDetector()), 3) == "loaded");
    std::string unstarted = saved(started);
    std::memset(unstarted.data(), 0, sizeof(int64_t));  // State::started, its first field
    CHECK(loads(unstarted, 3) == "ckpt: shift detector: 3 reference positions for 3 particles (not started)");
}
TEST_CASE("the detector on a turning container: a layer that starts to slide at t_on is found when it has moved the limit")
{
    // 100 particles of radius 4 mm (median diameter 8 mm, limit 4 mm) in a container turning at
    // 5 deg/s about (0.3, 0); the top 20 % start to slide along the floor at 0.1 m/s at t_on.
    ShiftCriterion c;
    c.sample_every_s = kDt;
    c.mass_fraction = 0.1;
    ShiftDetector d(c);
    std::vector<Vec2> ref;
    const std::vector<double> radius(100, 4e-3), mass(100, 0.15);
    for (int i = 0; i < 100; ++i) ref.emplace_back(0.01 * (i % 20), 0.01 * (i / 20));
    const double rate = 5.0 * M_PI / 180, t_on = 1.0, v = 0.1;
    const auto pose = [&](double t) {
        ContainerPose p;
        p.pivot_ref = p.pivot_now = Vec2(0.3, 0.0);
        p.angle_rad = rate * t;
        return p;
    };
    const auto positions = [&](double t) {
        std::vector<Vec2> pos;
        for (int i = 0; i < 100; ++i) {
            const Vec2 x = ref[i] + Vec2(i >= 80 && t > t_on ? v * (t - t_on) : 0.0, 0.0) - Vec2(0.3, 0.0);
            const double a = rate * t;
            pos.push_back(Vec2(0.3, 0.0) + Vec2(std::cos(a) * x.x() - std::sin(a) * x.y(), std::sin(a) * x.x() + std::cos(a) * x.y()));
        }
        return pos;
    };
    d.start(0.0, positions(0.0), radius, mass, pose(0.0));
    CHECK(d.limitM() == doctest::Approx(4e-3));
    for (int k = 0; k * kDt < 3.0; ++k) {
        const double t = k * kDt;
        REQUIRE(d.due(t, 1e-6));
        d.sample(t, rate * t * 180 / M_PI, positions(t), mass, pose(t));
    }
    REQUIRE(d.onset().found());
    const double expect = t_on + 4e-3 / v;  // moved the limit
    CHECK(d.onset().onset_s > expect - 1e-9);
    CHECK(d.onset().onset_s < expect + kDt + 1e-9);
    CHECK(d.movedFraction() == doctest::Approx(0.2));
}

namespace {

// One square (equivalent radius 5 mm: side 8.86 mm, bounding radius 6.27 mm) on the floor of a box,
// 190 mm from the bottom centre; wall friction 20 deg. kTiltByWalls tilts the box about the bottom
// centre at 2 deg/s.
const char* kSquareOnFloor = R"(title = "square on a floor"
seed = 2
[particles]
shape = "polygon"
sides = 4
radii = ["5 mm"]
fractions = [1.0]
count = 1
[contact]
friction_wall = "20 deg"
[container]
type = "box"
width = "400 mm"
height = "50 mm"
[procedure]
settle_max = "0.5 s"
run_after = "0 s"
[shift]
detect = true
end_run = true
[sensors]
window = "0 s"
[output]
vtk = false
pictures = false
)";
const char* kTiltByWalls = R"([[procedure.events]]
type = "tilt"
angle = "-30 deg"
duration = "15 s"
)";

fs::path squareScenario(const std::string& motion = kTiltByWalls)
{
    const fs::path p = fs::temp_directory_path() / ("orehold_square_" + std::to_string(getpid()) + ".toml");
    std::ofstream(p) << kSquareOnFloor << motion;
    return p;
}

nlohmann::json runSquare(const fs::path& dir, double stop_at, bool resume = false, const std::string& motion = kTiltByWalls)
{
    return runResults(squareScenario(motion).string(), dir, stop_at, resume);
}

struct Spread {
    int rows = 0;
    double x_m = 0, y_m = 0;
};

/// The range of series.csv's cargo centre of mass (hold axes) over the rows whose |roll| lies
/// between lo and hi deg.
Spread cargoSpreadWhileRoll(const fs::path& series, double lo_deg, double hi_deg)
{
    std::istringstream in(slurp(series));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> head;
    for (std::istringstream h(line); std::getline(h, line, ',');) head.push_back(line);
    auto column = [&](const char* name) { return size_t(std::find(head.begin(), head.end(), name) - head.begin()); };
    const size_t roll = column("roll_deg"), cx = column("cargo_x_m"), cy = column("cargo_y_m");
    REQUIRE(std::max({roll, cx, cy}) < head.size());
    Spread s;
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    while (std::getline(in, line)) {
        std::vector<double> v;
        for (std::istringstream r(line); std::getline(r, line, ',');) v.push_back(std::stod(line));
        if (std::abs(v[roll]) < lo_deg || std::abs(v[roll]) > hi_deg) continue;
        ++s.rows;
        x0 = std::min(x0, v[cx]), x1 = std::max(x1, v[cx]), y0 = std::min(y0, v[cy]), y1 = std::max(y1, v[cy]);
    }
    s.x_m = x1 - x0, s.y_m = y1 - y0;
    return s;
}

} // namespace

TEST_CASE("a square on a floor tilting by walls starts to slide at atan(mu), as the detector reports")
{
    const fs::path dir = fs::temp_directory_path() / ("orehold_square_run_" + std::to_string(getpid()));
    fs::remove_all(dir);
    const nlohmann::json r = runSquare(dir, INFINITY);
    REQUIRE(r.is_object());
    REQUIRE(r["shift_onset_deg"].is_number());
    // Past theta_c = atan(mu) = 20 deg the square accelerates down the floor at
    // g sin(theta - theta_c) / cos(theta_c) ~ g w tau / cos(theta_c) (w = 2 deg/s), so it has slid
    // the limit L (half its bounding diameter) after tau = (6 L cos(theta_c) / (g w))^(1/3) = 0.47 s,
    // at theta_c + w tau = 20.94 deg: the detector's reading, within 0.05 deg (measured 0.002; the
    // samples are 0.01 deg apart, the tangential spring's creep and sin(x) ~ x below that).
    const double theta_c = 20.0 * M_PI / 180, w = 2.0 * M_PI / 180, limit = r["shift_displacement_limit_m"].get<double>();
    CHECK(limit == doctest::Approx(5e-3 * std::sqrt(M_PI / 2)).epsilon(1e-9));
    const double tau = std::cbrt(6 * limit * std::cos(theta_c) / (9.81 * w));
    const double onset = -r["shift_onset_deg"].get<double>();  // the tilt is clockwise
    CHECK(onset == doctest::Approx((theta_c + w * tau) * 180 / M_PI).epsilon(0.05 / 21).scale(0));
    CHECK(r["shift_moved_fraction"].get<double>() == 1.0);
    const std::vector<std::string>& known = resultKeys();  // [[expect]] can name each
    for (const auto& [k, v] : r.items())
        if (k.rfind("shift_", 0) == 0) CHECK_MESSAGE(std::find(known.begin(), known.end(), k) != known.end(), k);

    // Stopped while tilting, before the onset, and resumed: the same onset to the bit.
    const fs::path parts = dir.string() + "_parts";
    fs::remove_all(parts);
    CHECK(runSquare(parts, r["shift_onset_s"].get<double>() - 2.0).is_null());
    const nlohmann::json resumed = runSquare(parts, INFINITY, true);
    REQUIRE(resumed.is_object());
    CHECK(resumed["shift_onset_deg"] == r["shift_onset_deg"]);
    CHECK(resumed["shift_onset_s"] == r["shift_onset_s"]);
    CHECK(slurp(dir / "series.csv") == slurp(parts / "series.csv"));
}

TEST_CASE("the square on the floor of a rolling hold starts to slide near atan(mu), in both frames alike")
{
    // A slow clockwise roll about the bottom centre, -30 sin(2 pi t / 68 s) deg, passes 21 deg at
    // w = 1.99 deg/s: the square slides from atan(mu) as on the tilting floor above and has moved the
    // limit at theta_c + w tau (20.94 deg; measured 20.947 in both frames, the same sample). In the
    // inertial frame the floor carries the square 190 mm x 1 deg = 3.3 mm per degree (the limit is
    // 3.1 mm): the detector must take the hold's rotation out, as it does for a tilt by walls.
    const double theta_c = 20.0 * M_PI / 180, amplitude = 30.0 * M_PI / 180, omega = 2 * M_PI / 68.0;
    const double w = amplitude * omega * std::cos(std::asin(21.0 / 30.0));
    double onset_deg[2] = {0, 0};
    const char* frames[2] = {"hold", "inertial"};
    for (int k = 0; k < 2; ++k) {
        CAPTURE(frames[k]);
        const fs::path dir = fs::temp_directory_path() / ("orehold_square_roll_" + std::to_string(getpid()) + frames[k]);
        fs::remove_all(dir);
        const std::string motion = fmt::format("[motion]\nframe = \"{}\"\nramp = \"0 s\"\nduration = \"20 s\"\n"
                                               "[[motion.roll]]\namplitude = \"-30 deg\"\nperiod = \"68 s\"\n", frames[k]);
        const nlohmann::json r = runSquare(dir, INFINITY, false, motion);
        REQUIRE(r.is_object());
        REQUIRE(r["shift_onset_deg"].is_number());
        onset_deg[k] = -r["shift_onset_deg"].get<double>();
        const double tau = std::cbrt(6 * r["shift_displacement_limit_m"].get<double>() * std::cos(theta_c) / (9.81 * w));
        CHECK(onset_deg[k] == doctest::Approx((theta_c + w * tau) * 180 / M_PI).epsilon(0.05 / 21).scale(0));
        CHECK(r["shift_moved_fraction"].get<double>() == 1.0);
        // Before it slides the square stays put in the hold's axes (series.csv's cargo_x_m, cargo_y_m),
        // while in the inertial frame it rises 190 mm x sin(roll) with the floor.
        const Spread spread = cargoSpreadWhileRoll(dir / "series.csv", 1.0, 15.0);
        CHECK(spread.rows > 100);
        CHECK(spread.x_m < 1e-4);
        CHECK(spread.y_m < 1e-4);
        fs::remove_all(dir);
    }
    // The frames solve the same motion: the onsets within a sample (0.01 deg) or two.
    CHECK(std::abs(onset_deg[0] - onset_deg[1]) < 0.03);
}
