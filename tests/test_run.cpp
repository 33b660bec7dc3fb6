// A scenario run end to end: the files it leaves, and a checkpointed run resumed to the same
// final state as an uninterrupted one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "errors.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "small_box.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const char* name)
{
    const fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    return d;
}

int runTo(const fs::path& dir, double stop_at, const std::vector<std::string>& sets = {})
{
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.stop_at_s = stop_at;
    opt.quiet = true;
    return Runner(loadScenario(kSmallBox, sets), opt).run();
}

} // namespace

TEST_CASE("a run leaves its files, and its summary closes the force balance")
{
    const fs::path dir = freshDir("orehold_run_files");
    REQUIRE(runTo(dir, INFINITY, {"output.pictures=true", "output.energy=true"}) == 0);
    for (const char* f : {"summary.json", "walls.csv", "series.csv", "surface.csv", "particles.csv", "final_particles.vtp",
                          "final_contacts.vtp", "particles.pvd", "frames/frame_00000_particles.vtp", "final.png",
                          "pressure.png", "pressure.svg", "series.png", "index.html", "run.js", "frames/index.js"})
        CHECK_MESSAGE(fs::exists(dir / f), f);
    const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
    // The page's frames: one per periodic frame, then the final state.
    int vtk_frames = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames"))
        vtk_frames += e.path().string().find("_particles.vtp") != std::string::npos;
    CHECK(slurp(dir / "frames/index.js") == fmt::format("OREHOLD.frameIndex({});\n", vtk_frames + 1));
    for (int k = 0; k <= vtk_frames; ++k)
        CHECK(fs::exists(dir / fmt::format("frames/frame_{:05d}.js", k)));
    CHECK(slurp(dir / "run.js").rfind("OREHOLD.run({", 0) == 0);
    // Janssen's bottom pressure from the summary's own numbers (a box: Janssen applies).
    const auto& r = s["results"];
    const double a = r["janssen"]["c1_per_m"].get<double>() * r["janssen"]["k0"].get<double>();
    const double gamma = r["bulk_density_kg_m3"].get<double>() * s["scenario"]["gravity_m_s2"].get<double>();
    CHECK(r["janssen"]["unit_weight_n_m3"].get<double>() == doctest::Approx(gamma));
    CHECK(r["janssen"]["bottom_pa"].get<double>() ==
          doctest::Approx(gamma / a * (1 - std::exp(-a * r["surface_height_m"].get<double>()))).epsilon(1e-12));
    CHECK(s["results"]["particles"] == 200);
    std::vector<std::string> keys;  // what [[expect]] accepts is what the runner writes
    for (const auto& [k, v] : s["results"].items()) keys.push_back(k);
    std::vector<std::string> known = resultKeys();
    known.erase(std::find(known.begin(), known.end(), "pour"));  // fill = pour only
    known.erase(std::find(known.begin(), known.end(), "pressure_history"));  // with a [motion] only
    // ... less the shift detector's, written with [shift] only (tests/test_shift_detector.cpp).
    known.erase(std::remove_if(known.begin(), known.end(), [](const std::string& k) { return k.rfind("shift_", 0) == 0; }),
                known.end());
    std::sort(known.begin(), known.end());
    CHECK(keys == known);
    CHECK(s["results"]["force_balance"].get<double>() == doctest::Approx(1.0).epsilon(1e-3).scale(0));
    CHECK(s["timings"]["settle_phases_not_settled"] == 0);
    // The one settle of a lattice fill, as the forecast names it, and the criterion ended it.
    const auto& settle = s["timings"]["settle"];
    REQUIRE(settle.size() == 1);
    CHECK(settle[0]["phase"] == "settle");
    CHECK(settle[0]["settled"] == true);
    CHECK(settle[0]["start_s"] == 0.0);
    CHECK(settle[0]["simulated_s"] == s["timings"]["settle_time_s"]);
    CHECK(settle[0]["simulated_s"].get<double>() < 1.0);  // settle_max
    CHECK(settle[0]["kinetic_energy_per_particle_j_m"].get<double>() < s["scenario"]["procedure"]["settle_energy_j_m"].get<double>());
    CHECK(s["scenario"]["contact"]["friction_particle_deg"].get<double>() == doctest::Approx(34.0));
    // The energy balance closes (tests/test_energy.cpp checks its terms to 1 %). Here within 2 %:
    // this settling box's critical tangential dashpots and locking caps make slip rates that
    // alternate from step to step, where the books' step conventions differ by about 1.2 %
    // (README, "Energy balance"); a dropped term is tens of per cent.
    CHECK(std::abs(r["energy"]["residual_fraction"].get<double>()) < 0.02);
    CHECK(r["energy"]["work_gravity_j_m"].get<double>() > 0.0);
    CHECK(s["build"]["box2d"] == "2.4.1");
    CHECK(s["build"]["cores"].get<unsigned>() >= 1);
    CHECK(!s["build"]["git_describe"].get<std::string>().empty());
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        CHECK_MESSAGE(entry.path().string().find(".tmp") == std::string::npos, entry.path().string());
}

TEST_CASE("a settle phase that settle_max ends is named, with where its kinetic energy was left")
{
    // 0.1 s after the lattice's release its upper rows still fall (0.98 m/s by then, 0.05 m
    // down) while the lowest have landed on the floor: the energy is in the upper rows' discs.
    const fs::path dir = freshDir("orehold_run_unsettled");
    REQUIRE(runTo(dir, INFINITY, {"procedure.settle_max=\"0.1 s\"", "expect=[]"}) == 0);
    const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
    CHECK(s["timings"]["settle_phases_not_settled"] == 1);
    const auto& settle = s["timings"]["settle"];
    REQUIRE(settle.size() == 1);
    CHECK(settle[0]["settled"] == false);
    CHECK(settle[0]["simulated_s"].get<double>() == doctest::Approx(0.1).epsilon(1e-3));
    CHECK(settle[0]["forecast_assumed_s"] == 0.1);  // 25 % of settle_max, at least settle_min (0.1 s)
    CHECK(settle[0]["kinetic_energy_per_particle_j_m"].get<double>() > s["scenario"]["procedure"]["settle_energy_j_m"].get<double>());
    const auto& left = settle[0]["energy_left_in"];
    CHECK(left["share"] == 0.9);
    CHECK(left["particles"].get<int>() > 10);
    CHECK(left["particles"].get<int>() < 200);
    // Inside the 100 mm box, across most of it, and above its landed bottom rows (two diameters).
    const double x0 = left["x_m"][0].get<double>(), x1 = left["x_m"][1].get<double>();
    CHECK(x0 > 0.0);
    CHECK(x1 < 0.1);
    CHECK(x1 - x0 > 0.05);
    CHECK(left["y_m"][0].get<double>() > 0.02);
    CHECK(left["y_m"][0].get<double>() < left["y_m"][1].get<double>());
}

TEST_CASE("a layered fill records each layer's settle phase by its number, one after the other")
{
    const fs::path dir = freshDir("orehold_run_layers");
    REQUIRE(runTo(dir, INFINITY, {"particles.fill=\"layers\"", "particles.layers=2", "procedure.settle_max=\"0.15 s\"",
                                  "expect=[]"}) == 0);
    const auto t = nlohmann::json::parse(slurp(dir / "summary.json"))["timings"];
    const auto& settle = t["settle"];
    REQUIRE(settle.size() == 2);
    CHECK(t["settle_phases"] == 2);
    CHECK(settle[0]["phase"] == "settle layer 1");
    CHECK(settle[1]["phase"] == "settle layer 2");
    CHECK(settle[0]["start_s"] == 0.0);
    const double end_0 = settle[0]["start_s"].get<double>() + settle[0]["simulated_s"].get<double>();
    CHECK(settle[1]["start_s"].get<double>() == doctest::Approx(end_0).epsilon(1e-12));
    CHECK(t["settle_time_s"].get<double>() ==
          doctest::Approx(settle[0]["simulated_s"].get<double>() + settle[1]["simulated_s"].get<double>()).epsilon(1e-12));
    int unsettled = 0;
    for (const auto& r : settle) unsettled += !r["settled"].get<bool>();
    CHECK(t["settle_phases_not_settled"] == unsettled);
}

TEST_CASE("a sink that would take every particle left stops the run, saying the container has emptied")
{
    // The sink at 100 mm, inside the 200 mm box: it takes the lattice's lower rows at once and
    // the rest as they fall past it, never all but some; a World of none would have no time step.
    const fs::path dir = freshDir("orehold_run_emptied");
    std::string message;
    try {
        runTo(dir, INFINITY, {"container.sink_below=\"100 mm\""});
    } catch (const SimulationError& e) {
        message = e.what();
    }
    CHECK(message.find("below sink_below (100 mm), after ") != std::string::npos);
    CHECK(message.find("after 0 taken") == std::string::npos);
    CHECK(message.find("the container has emptied and nothing is left to measure") != std::string::npos);
}

TEST_CASE("checkpoint and resume reach the same final state as an uninterrupted run")
{
    const fs::path whole = freshDir("orehold_run_whole"), parts = freshDir("orehold_run_parts");
    REQUIRE(runTo(whole, INFINITY) == 0);
    // Stop twice: once while settling, once in the measuring window.
    REQUIRE(runTo(parts, 0.15) == 130);
    REQUIRE(fs::exists(parts / "checkpoint.bin"));
    RunOptions opt;
    opt.out_dir = parts.string();
    opt.quiet = true;
    const ScenarioDef sc = loadScenario(kSmallBox, {});
    const double t_measure = nlohmann::json::parse(slurp(whole / "summary.json"))["timings"]["simulated_s"].get<double>() - 0.02;
    opt.stop_at_s = t_measure;
    REQUIRE(Runner::resume(sc, opt).run() == 130);
    opt.stop_at_s = INFINITY;
    REQUIRE(Runner::resume(sc, opt).run() == 0);
    CHECK(slurp(whole / "particles.csv") == slurp(parts / "particles.csv"));
    CHECK(slurp(whole / "walls.csv") == slurp(parts / "walls.csv"));
    CHECK(slurp(whole / "series.csv") == slurp(parts / "series.csv"));
    // The settle phase ended in the second part: the third's summary has it from the checkpoint.
    const auto timings = [](const fs::path& d) { return nlohmann::json::parse(slurp(d / "summary.json"))["timings"]; };
    REQUIRE(timings(whole)["settle"].size() == 1);
    CHECK(timings(parts)["settle"] == timings(whole)["settle"]);
    CHECK(timings(parts)["settle_time_s"] == timings(whole)["settle_time_s"]);
}
