// Pressure time histories in a moving hold (app/run/pressure_history.h): the harmonic fit on
// made-up signals, and a disc resting in a 90 deg V that rolls slowly about the disc's centre,
// where the plates' forces are known in closed form.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "run/cargo_shape.h"
#include "run/pressure_history.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "run_results.h"
#include "small_box.h"

using namespace oh;
namespace fs = std::filesystem;

TEST_CASE("harmonic fit: mean, creep, two harmonics and the first one's phase of a made-up signal")
{
    // y = 3 + 0.1 (t - 1) + 2 sin(w (t - 1) - 30 deg) + 0.5 sin(2 w (t - 1) - 100 deg), period 0.8 s,
    // sampled every 0.01 s over [1, 3.4] (3 periods): the fit returns each coefficient.
    const double period = 0.8, w = 2 * M_PI / period, deg = M_PI / 180;
    std::vector<double> t, y;
    for (int k = 0; k <= 400; ++k) {
        const double s = 0.01 * k, x = s - 1;
        t.push_back(s);
        y.push_back(3 + 0.1 * x + 2 * std::sin(w * x - 30 * deg) + 0.5 * std::sin(2 * w * x - 100 * deg));
    }
    const HarmonicFit f = fitHarmonics(t, y, 1.0, 3.4, period);
    CHECK(f.samples == 241);
    CHECK(f.mean == doctest::Approx(3 + 0.1 * 1.2).epsilon(1e-9));
    CHECK(f.amplitude_1 == doctest::Approx(2).epsilon(1e-9));
    CHECK(f.amplitude_2 == doctest::Approx(0.5).epsilon(1e-9));
    CHECK(f.phase_1_deg == doctest::Approx(30).epsilon(1e-9));
    double hi = -INFINITY, lo = INFINITY;
    for (size_t k = 0; k < t.size(); ++k)
        if (t[k] >= 1.0 && t[k] <= 3.4) hi = std::max(hi, y[k]), lo = std::min(lo, y[k]);
    CHECK(f.max == hi);
    CHECK(f.min == lo);

    // Without a period (a motion CSV): the samples' mean, max and min, no harmonics.
    const HarmonicFit plain = fitHarmonics(t, y, 1.0, 3.4, NAN);
    double sum = 0;
    for (size_t k = 100; k <= 340; ++k) sum += y[k];
    CHECK(plain.mean == doctest::Approx(sum / 241).epsilon(1e-12));
    CHECK(std::isnan(plain.amplitude_1));
    // Too few samples, and a constant: nothing to fit; no phase for a flat signal.
    CHECK(std::isnan(fitHarmonics(t, y, 1.0, 1.05, period).mean));
    const HarmonicFit flat = fitHarmonics(t, std::vector<double>(t.size(), 4.0), 1.0, 3.4, period);
    CHECK(flat.mean == 4.0);
    CHECK(flat.amplitude_1 == 0.0);
    CHECK(std::isnan(flat.phase_1_deg));

    CHECK(phaseDifferenceDeg(170, -170) == doctest::Approx(-20));
    CHECK(phaseDifferenceDeg(-170, 170) == doctest::Approx(20));
    CHECK(phaseDifferenceDeg(180, 0) == doctest::Approx(180));
    CHECK(phaseDifferenceDeg(-180, 0) == doctest::Approx(180));
}

TEST_CASE("the cargo in the hold's axes: centre of mass and the surface's angle")
{
    // A layer of discs whose tops rise 10 deg towards +x: columns one bin wide, each top on the line.
    std::vector<Vec2> pos;
    std::vector<double> radius, mass;
    const double slope = std::tan(10 * M_PI / 180);
    for (int k = 0; k < 40; ++k)
        for (int j = 0; j < 3; ++j) {
            const double x = 0.0025 + 0.005 * k;
            pos.emplace_back(x, 0.05 + slope * x - 0.004 * j);
            radius.push_back(0.001);
            mass.push_back(j == 0 ? 2.0 : 1.0);
        }
    const CargoInHold c = cargoInHold(pos, radius, mass, 0.0, 0.2, 0.005);
    CHECK(c.surface_angle_deg == doctest::Approx(10).epsilon(1e-9));
    CHECK(c.com_x_m == doctest::Approx(0.1).epsilon(1e-12));
    double ym = 0;
    for (size_t i = 0; i < pos.size(); ++i) ym += mass[i] * pos[i].y();
    CHECK(c.com_y_m == doctest::Approx(ym / 160).epsilon(1e-12));
    // Mirrored: falling towards +x.
    for (Vec2& p : pos) p.x() = 0.2 - p.x();
    CHECK(cargoInHold(pos, radius, mass, 0.0, 0.2, 0.005).surface_angle_deg == doctest::Approx(-10).epsilon(1e-9));
}

namespace {

// One disc (radius 10 mm) in a 90 deg V of two plates 70.7 mm long, one bin each; the disc's centre
// rests at (0, r sqrt 2), the roll's centre, so the roll's frame forces on it vanish. Frictionless
// plates: with friction a disc in a V is statically indeterminate (the tangential springs keep
// whatever the landing left), without it the plates' forces follow from the weight alone.
const char* kDiscInV = R"(title = "disc in a V"
seed = 1
[particles]
radii = ["10 mm"]
fractions = [1.0]
count = 1
[contact]
friction_wall = "0 deg"
[container]
type = "hold"
points = [["-50 mm", "50 mm"], ["0 mm", "0 mm"], ["50 mm", "50 mm"]]
names = ["left", "right"]
[procedure]
settle_max = "0.5 s"
run_after = "0 s"
[sensors]
bins = 1
window = "0 s"
[output]
series_every = "0.01 s"
vtk = false
pictures = true
frame_every = "0 s"
[motion]
frame = "{}"
centre = ["0 mm", "14.1421 mm"]
ramp = "1 s"
duration = "4 s"
)";
const char* kRoll = "[[motion.roll]]\namplitude = \"20 deg\"\nperiod = \"1 s\"\nphase = \"30 deg\"\n";

nlohmann::json runDiscInV(const fs::path& dir, const std::string& frame, double stop_at = INFINITY, bool resume = false,
                          const char* motion = kRoll)
{
    const fs::path file = fs::temp_directory_path() / fmt::format("orehold_disc_v_{}_{}.toml", getpid(), frame);
    std::ofstream(file) << fmt::format(fmt::runtime(kDiscInV), frame) << motion;
    const nlohmann::json r = runResults(file.string(), dir, stop_at, resume, 1);  // one particle: one thread
    fs::remove(file);
    return r;
}

} // namespace

TEST_CASE("a disc in a V rolling slowly: the plates' force histories as in closed form, in both frames")
{
    // Quasi-static (the contact's period is microseconds, the roll's 1 s), the disc at the roll's
    // centre: hold-frame gravity g(-sin th, -cos th) on the plates of normals (1, 1)/sqrt2 (left)
    // and (-1, 1)/sqrt2 gives N_left = W (cos th + sin th) / sqrt2, N_right = W (cos th - sin th) / sqrt2,
    // W the disc's weight. With th = A sin(x), x = w t + 30 deg: cos th = J0(A) + 2 J2(A) cos(2 x) + ...,
    // sin th = 2 J1(A) sin(x) + ..., so over whole periods mean = W J0 / sqrt2, the first harmonic
    // sqrt2 W J1 (left in phase with the roll, right in opposition: the lags count from the roll's
    // own phase), the second sqrt2 W J2. Measured
    // (both frames): mean to 1e-8, first harmonic 3e-4 low and second 7e-4 (the samples are means over
    // 0.01 s intervals, and peaks fall between them), lags 0.002 deg, extremes 5e-4. Asked: 0.1 %,
    // 0.2 %, 1 %, 0.1 deg, 0.1 %.
    const double a = 20 * M_PI / 180, root2 = std::sqrt(2.0);
    for (const char* frame : {"hold", "inertial"}) {
        CAPTURE(frame);
        const fs::path dir = fs::temp_directory_path() / fmt::format("orehold_disc_v_run_{}_{}", getpid(), frame);
        fs::remove_all(dir);
        const nlohmann::json r = runDiscInV(dir, frame);
        REQUIRE(r.is_object());
        const double weight = r["weight_n_m"].get<double>();
        const nlohmann::json& basis = r["pressure_history"];
        CHECK(basis["reference"] == "roll");
        CHECK(basis["period_s"].get<double>() == doctest::Approx(1.0));
        CHECK(basis["reference_amplitude"].get<double>() == doctest::Approx(20.0).epsilon(1e-3));
        for (int k = 0; k < 2; ++k) {
            const nlohmann::json& wall = r["walls"][k];
            CAPTURE(wall["name"]);
            const nlohmann::json& p = wall["history"]["plate"];
            CHECK(p["mean_n_m"].get<double>() == doctest::Approx(weight * std::cyl_bessel_j(0.0, a) / root2).epsilon(1e-3));
            CHECK(p["amplitude_1_n_m"].get<double>() == doctest::Approx(root2 * weight * std::cyl_bessel_j(1.0, a)).epsilon(2e-3));
            CHECK(p["amplitude_2_n_m"].get<double>() ==
                  doctest::Approx(root2 * weight * std::cyl_bessel_j(2.0, a)).epsilon(0.01));
            CHECK(std::abs(std::abs(p["lag_deg"].get<double>()) - (k == 0 ? 0.0 : 180.0)) < 0.1);
            // The plate's one bin: its force over the plate's length (1 m thick).
            const nlohmann::json& bins = wall["history"]["bins"];
            CHECK(bins["mean_pa"][0].get<double>() == doctest::Approx(p["mean_n_m"].get<double>() / (0.05 * root2)).epsilon(1e-9));
            CHECK(bins["max_pa"][0].get<double>() == doctest::Approx(p["max_n_m"].get<double>() / (0.05 * root2)).epsilon(1e-9));
            // The extremes, at th = A and -A (N_left grows with th up to 45 deg; N_right the other way).
            CHECK(p["max_n_m"].get<double>() == doctest::Approx(weight * (std::cos(a) + std::sin(a)) / root2).epsilon(1e-3));
            CHECK(p["min_n_m"].get<double>() == doctest::Approx(weight * (std::cos(a) - std::sin(a)) / root2).epsilon(1e-3));
        }
        CHECK(fs::exists(dir / "bins.csv"));
        CHECK(fs::exists(dir / "pictures/roll_port_down.png"));
        CHECK(fs::exists(dir / "pictures/roll_starboard_down.png"));
        if (std::string(frame) == "hold") {
            // Stopped mid-roll (mid-interval) and resumed: bins.csv to the bit.
            const fs::path parts = dir.string() + "_parts";
            fs::remove_all(parts);
            CHECK(runDiscInV(parts, frame, r["pressure_history"]["window_s"][0].get<double>() + 1.2345, false).is_null());
            REQUIRE(runDiscInV(parts, frame, INFINITY, true).is_object());
            CHECK(slurp(dir / "bins.csv") == slurp(parts / "bins.csv"));
            fs::remove_all(parts);
        }
        fs::remove_all(dir);
    }
}

TEST_CASE("a disc in a V heaving: without a roll the heave is the reference, and the plates answer in opposition")
{
    // Heave z = H sin(w t), H = 5 mm, period 1 s: the plates carry W (1 + z''/g) / sqrt2 =
    // W (1 - (H w^2 / g) sin(w t)) / sqrt2 each, a first harmonic of W H w^2 / (g sqrt2) lagging the
    // heave by 180 deg (pressed hardest at the trough).
    const fs::path dir = fs::temp_directory_path() / fmt::format("orehold_disc_v_heave_{}", getpid());
    fs::remove_all(dir);
    const nlohmann::json r = runDiscInV(dir, "hold", INFINITY, false, "[[motion.heave]]\namplitude = \"5 mm\"\nperiod = \"1 s\"\n");
    REQUIRE(r.is_object());
    CHECK(r["pressure_history"]["reference"] == "heave");
    CHECK(r["pressure_history"]["reference_amplitude"].get<double>() == doctest::Approx(0.005).epsilon(1e-3));
    const double weight = r["weight_n_m"].get<double>(), w = 2 * M_PI;
    for (int k = 0; k < 2; ++k) {
        const nlohmann::json& p = r["walls"][k]["history"]["plate"];
        CHECK(p["mean_n_m"].get<double>() == doctest::Approx(weight / std::sqrt(2.0)).epsilon(1e-3));
        CHECK(p["amplitude_1_n_m"].get<double>() == doctest::Approx(weight * 0.005 * w * w / (9.81 * std::sqrt(2.0))).epsilon(0.01));
        CHECK(std::abs(std::abs(p["lag_deg"].get<double>()) - 180.0) < 0.5);
    }
    fs::remove_all(dir);
}
