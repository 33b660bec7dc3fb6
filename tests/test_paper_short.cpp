// Shortened versions of the paper's experiments that still check physics: Janssen's saturation in
// a narrow box, the repose angle rising with the rotation cap, and a tilt loading the low wall.
#include <doctest/doctest.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run/runner.h"
#include "scenario/scenario.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

nlohmann::json runScenario(const std::string& rel, const std::vector<std::string>& sets, const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("orehold_paper_" + name);
    fs::remove_all(dir);
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    std::vector<std::string> all = sets;
    all.push_back("output.vtk=false");
    all.push_back("output.pictures=false");
    all.push_back("expect=[]");  // the tutorial's expectations are for the tutorial as written
    REQUIRE(Runner(loadScenario(std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + rel, all), opt).run() == 0);
    std::ifstream in(dir / "summary.json");
    std::stringstream s;
    s << in.rdbuf();
    return nlohmann::json::parse(s.str())["results"];
}

double wallForce(const nlohmann::json& r, const char* wall, const char* what)
{
    for (const auto& w : r["walls"])
        if (w["name"] == wall) return w[what].get<double>();
    FAIL("no wall " << wall);
    return 0;
}

} // namespace

TEST_CASE("narrow box: bottom pressure below hydrostatic and saturating with depth (Janssen)" * doctest::test_suite("slow"))
{
    // 60 mm wide, poured in layers. Hydrostatic would double the bottom pressure from 200 to 400
    // discs and equal the weight; Janssen's walls carry a growing share.
    auto run = [](int n) {
        return runScenario("tutorial/small_box.toml",
                           {"container.width=\"60 mm\"", "container.height=\"900 mm\"", fmt::format("particles.count={}", n),
                            "particles.fill=\"layers\"", "particles.layers=8", "output.frame_every=\"0 s\""},
                           fmt::format("janssen_{}", n));
    };
    const auto r200 = run(200), r400 = run(400);
    const double p200 = wallForce(r200, "bottom", "normal_force_n_m"), p400 = wallForce(r400, "bottom", "normal_force_n_m");
    const double w200 = r200["weight_n_m"].get<double>(), w400 = r400["weight_n_m"].get<double>();
    INFO("bottom/weight: " << p200 / w200 << " (200), " << p400 / w400 << " (400)");
    CHECK(p400 < 0.7 * w400);
    // Janssen: p400 / p200 = 1.18, hydrostatic 2. Seeds 1-4 of this box gave 1.37, 1.04, 1.52
    // (seed 3, the file's), 1.45: mean 1.34, SD 0.21; the bound keeps 2.4 SD from hydrostatic.
    CHECK(p400 < 1.7 * p200);
    CHECK(r400["force_balance"].get<double>() == doctest::Approx(1.0).epsilon(1e-3).scale(0));
}

TEST_CASE("repose angle of a small heap rises with the rotation cap M_lim" * doctest::test_suite("slow"))
{
    auto angle = [](double m_lim) {
        const auto r = runScenario("paper/repose.toml",
                                   {"particles.count=400", "container.width=\"120 mm\"", "container.height=\"300 mm\"",
                                    fmt::format("contact.rolling_limit={}", m_lim)},
                                   fmt::format("repose_{}", m_lim));
        return r["surface_fit"]["angle_deg"].get<double>();
    };
    const double free_discs = angle(0.0), capped = angle(2.5);
    INFO("M_lim = 0: " << free_discs << " deg; M_lim = 2.5 m g r: " << capped << " deg");
    CHECK(capped > free_discs + 5.0);
    CHECK(capped > 15.0);
}

TEST_CASE("a tilt raises the pressure on the low wall and lowers it on the high one" * doctest::test_suite("slow"))
{
    // The upright reference runs the same procedure with a 0-deg tilt, so both are measured at
    // the same time after settling.
    auto run = [](int deg) {
        return runScenario("tutorial/small_box.toml",
                           {"procedure.run_after=\"0.5 s\"", "sensors.window=\"0.2 s\"", "output.frame_every=\"0 s\"",
                            "particles.count=400", "container.width=\"150 mm\"",
                            fmt::format("procedure.events=[{{type=\"tilt\", angle=\"{} deg\", duration=\"1.5 s\"}}]", deg)},
                           fmt::format("tilt_{}", deg));
    };
    const auto up = run(0), tilt = run(15);
    const double dl = wallForce(tilt, "left", "normal_force_n_m") - wallForce(up, "left", "normal_force_n_m");
    const double dr = wallForce(tilt, "right", "normal_force_n_m") - wallForce(up, "right", "normal_force_n_m");
    INFO("low (left) wall change " << dl << " N/m, high (right) wall change " << dr << " N/m");
    CHECK(dl > 0.0);
    CHECK(dr < 0.0);
}
