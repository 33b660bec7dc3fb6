// [[expect]] in a scenario: read and refused with file:line, then checked against results.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "errors.h"
#include "scenario/scenario.h"
#include "temp_scenario.h"

using namespace oh;

namespace {

std::string writeTemp(const std::string& text) { return writeTempScenario("[particles]\ncount = 50\n" + text); }

std::string errorOf(const std::string& text)
{
    const std::string path = writeTemp(text);
    std::string msg = "(no error)";
    try {
        loadScenario(path, {});
    } catch (const InputError& e) {
        msg = e.what();
    }
    std::remove(path.c_str());
    return msg.rfind(path, 0) == 0 ? msg.substr(path.size()) : "(message does not start with the file) " + msg;
}

const nlohmann::json kResults = {
    {"force_balance", 0.999},
    {"surface_fit", {{"angle_deg", 25.0}, {"x_range_m", {0.1, 0.3}}}},
    {"walls", {{{"name", "bottom"}, {"normal_force_n_m", 12.5}}, {{"name", "left"}, {"normal_force_n_m", 3.0}}}},
};

ExpectDef range(const std::string& key, double lo, double hi)
{
    ExpectDef d;
    d.key = key, d.min = lo, d.max = hi;
    return d;
}

} // namespace

TEST_CASE("[[expect]]: a range, or a value with a tolerance")
{
    const std::string path = writeTemp("[[expect]]\nkey = \"force_balance\"\nmin = 0.99\nmax = 1.01\n"
                                       "[[expect]]\nkey = \"walls.bottom.normal_force_n_m\"\nvalue = 10.0\ntolerance = 0.5\n"
                                       "[[expect]]\nkey = \"surface_fit.angle_deg\"\nmin = 20.0\n");
    const ScenarioDef sc = loadScenario(path, {});
    REQUIRE(sc.expect.size() == 3);
    CHECK(sc.expect[0].min == 0.99);
    CHECK(sc.expect[0].max == 1.01);
    CHECK(sc.expect[1].min == doctest::Approx(9.5));
    CHECK(sc.expect[1].max == doctest::Approx(10.5));
    CHECK(sc.expect[2].min == 20.0);
    CHECK(std::isinf(sc.expect[2].max));
    CHECK(sc.expect[1].where == path + ":7");
    std::remove(path.c_str());
}

TEST_CASE("[[expect]]: bad entries name the file, the line and the key")
{
    CHECK(errorOf("[[expect]]\nkey = \"angle\"\nmin = 1.0\n") ==
          ":4: expect[0].key: \"angle\": no result \"angle\" (allowed: particles, removed_particles, total_mass_kg_m, "
          "weight_n_m, surface_height_m, bulk_density_kg_m3, walls, force_balance, kinetic_energy_j_m, surface_fit, surface_sampled, window_s, janssen, "
          "rule, cargo, trim, pour, shift_onset_deg, shift_onset_s, shift_moved_fraction, shift_displacement_limit_m, shift_criterion, "
          "pressure_history, energy)");
    CHECK(errorOf("[[expect]]\nkey = \"walls.front.normal_force_n_m\"\nmin = 1.0\n").find(
              ":4: expect[0].key: \"walls.front.normal_force_n_m\": expected walls.<wall>.<field> with <wall> one of bottom, left, right") == 0);
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\nmin = 2.0\nmax = 1.0\n") == ":6: expect[0].max: 1 is below min = 2");
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\nvalue = 1.0\n") == ":3: expect[0].tolerance: value and tolerance go together");
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\nvalue = 1.0\ntolerance = -0.1\n").find(":6: expect[0].tolerance: -0.1 is out of range") == 0);
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\nvalue = 1.0\ntolerance = 0.1\nmax = 2.0\n") ==
          ":4: expect[0].key: give min and/or max, or value with tolerance");
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\n") == ":4: expect[0].key: give min and/or max, or value with tolerance");
    CHECK(errorOf("[[expect]]\nkey = \"force_balance\"\nmin = 0.5\nmean = 1.0\n").find(":6: expect[0].mean: unknown key") == 0);
    CHECK(errorOf("[[expect]]\nkey = \"surface_fit..angle_deg\"\nmin = 1.0\n").find(":4: expect[0].key: expected a dotted path") == 0);
}

TEST_CASE("expectations checked against results: bounds inclusive, a missing key fails")
{
    CHECK(resultAt(kResults, "walls.left.normal_force_n_m") == 3.0);
    CHECK(resultAt(kResults, "walls.0.normal_force_n_m") == 12.5);
    CHECK(resultAt(kResults, "surface_fit.x_range_m.1") == 0.3);
    CHECK(resultAt(kResults, "walls.top.normal_force_n_m").is_null());
    const std::vector<ExpectOutcome> o = checkExpectations(
        {range("force_balance", 0.999, 1.0), range("force_balance", 0.9995, 1.0), range("walls.bottom.normal_force_n_m", 10, 12.5),
         range("surface_fit.angle_deg", -INFINITY, 24.99), range("surface_fit.angle_se_deg", 0, 1)},
        kResults);
    REQUIRE(o.size() == 5);
    CHECK(o[0].passed);
    CHECK_FALSE(o[1].passed);
    CHECK(o[2].passed);
    CHECK(o[2].value == 12.5);
    CHECK_FALSE(o[3].passed);
    CHECK_FALSE(o[4].passed);
    CHECK(std::isnan(o[4].value));
    CHECK(describe(o[1]) == "expect force_balance = 0.999 in [0.9995, 1]: FAIL");
    CHECK(describe(o[0]) == "expect force_balance = 0.999 in [0.999, 1]: pass");
    const nlohmann::json j = expectationsJson(o);
    CHECK(j[3]["min"].is_null());
    CHECK(j[3]["max"] == 24.99);
    CHECK(j[4]["value"].is_null());
    CHECK(j[1]["passed"] == false);
}
