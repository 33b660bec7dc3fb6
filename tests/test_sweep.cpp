// orehold sweep, without running anything: --vary parsing and refusal, the combinations, the
// table, and what a run folder says about its run.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "errors.h"
#include "sweep/sweep_forecast.h"
#include "sweep/sweep_jobs.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_table.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

const std::string kSmallBox = std::string(OREHOLD_SOURCE_DIR) + "/scenarios/tutorial/small_box.toml";

std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

nlohmann::json fakeSummary(double angle, bool passed)
{
    // A layered fill whose second and third layers ran to settle_max.
    const nlohmann::json settle = {{{"phase", "settle layer 1"}, {"settled", true}},
                                   {{"phase", "settle layer 2"}, {"settled", false}},
                                   {{"phase", "settle layer 3"}, {"settled", false}}};
    return {{"timings", {{"wall_seconds", 1.5}, {"settle", settle}}},
            {"run_time", {{"actual_s", 1.25}, {"forecast_s", 0.75}}},
            {"results", {{"particles", 200}, {"surface_fit", {{"angle_deg", angle}, {"method", "text is left out"}}},
                         {"walls", {{{"name", "bottom"}, {"normal_force_n_m", 12.5}, {"force_n_m", {0.25, -12.5}}}}}}},
            {"expectations", {{{"key", "surface_fit.angle_deg"}, {"passed", passed}}}}};
}

} // namespace

TEST_CASE("--vary: values split at top-level commas, TOML quotes and brackets kept whole")
{
    const Vary a = parseVary("contact.friction_particle=\"20 deg\", \"30,5 deg\"");
    CHECK(a.key == "contact.friction_particle");
    CHECK(a.values == std::vector<std::string>{"\"20 deg\"", "\"30,5 deg\""});
    CHECK(parseVary("particles.radii=[\"3 mm\",\"4 mm\"],[\"5 mm\"]").values ==
          std::vector<std::string>{"[\"3 mm\",\"4 mm\"]", "[\"5 mm\"]"});
    CHECK(parseVary("contact.rolling_limit=0.5").values == std::vector<std::string>{"0.5"});
    CHECK(displayValue("\"20 deg\"") == "20 deg");
    CHECK(displayValue("2") == 2);
    CHECK(displayValue("[\"3 mm\"]") == "[\"3 mm\"]");
    CHECK(contains(errorOf([] { parseVary("contact.rolling_limit"); }), "expected key=v1,v2"));
    CHECK(contains(errorOf([] { parseVary("contact.rolling_limit=0.5,,2.5"); }), "--vary contact.rolling_limit: an empty value"));
    CHECK(contains(errorOf([] { parseVary("contact.slip_reset=\"spring"); }), "--vary contact.slip_reset: unbalanced"));
}

TEST_CASE("the plan: every combination times the seeds, first --vary slowest, one folder each")
{
    const std::vector<Vary> vary = {{"contact.rolling_limit", {"0.5", "2.5"}},
                                    {"contact.slip_reset", {"\"spring\"", "\"spring_dashpot\"", "\"spring dashpot\""}}};
    const std::vector<PlannedRun> plan = expandPlan(vary, {1, 2});
    REQUIRE(plan.size() == 12);
    CHECK(plan[0].sets == std::vector<std::pair<std::string, std::string>>{{"contact.rolling_limit", "0.5"}, {"contact.slip_reset", "\"spring\""}});
    CHECK(plan[0].seed == 1);
    CHECK(plan[1].seed == 2);
    CHECK(plan[2].sets[1].second == "\"spring_dashpot\"");
    CHECK(plan[6].sets[0].second == "2.5");
    CHECK(plan[11].sets[1].second == "\"spring dashpot\"");
    std::set<std::string> dirs;
    for (const PlannedRun& r : plan) dirs.insert(r.dir);
    CHECK(dirs.size() == plan.size());  // "spring dashpot" and "spring_dashpot" do not share a folder
    CHECK(plan[0].dir.rfind("contact.rolling_limit=0.5_contact.slip_reset=spring_seed1_", 0) == 0);
    CHECK(runDirName(plan[0].sets, 1) == plan[0].dir);  // the same values find the same folder again
    CHECK(runSets(plan[3]) == std::vector<std::string>{"contact.rolling_limit=0.5", "contact.slip_reset=\"spring_dashpot\"", "seed=2"});
    CHECK(expandPlan({}, {3}).size() == 1);
    CHECK(contains(errorOf([&] { expandPlan({vary[0], vary[0]}, {1}); }), "--vary contact.rolling_limit: given twice"));
    CHECK(contains(errorOf([] { expandPlan({{"seed", {"1"}}}, {1}); }), "--seeds"));
}

TEST_CASE("bad --vary keys and values are refused before anything runs, naming the key")
{
    const auto refuse = [](const std::vector<Vary>& vary) {
        return errorOf([&] { validatePlan(kSmallBox, expandPlan(vary, {1})); });
    };
    CHECK(contains(refuse({{"contact.frictionz", {"0.5"}}}), "contact.frictionz: unknown key"));
    const std::string bad = refuse({{"contact.friction_particle", {"\"20 deg\"", "\"95 deg\""}}});
    CHECK(contains(bad, "--vary contact.friction_particle: value \"95 deg\" refused"));
    CHECK(contains(bad, "(allowed: [0, 90) deg)"));
    CHECK(contains(refuse({{"contact.slip_reset", {"spring"}}}), "--vary contact.slip_reset: value spring refused"));
    // Each value alone is fine; one pair of them is not.
    const std::string pair = refuse({{"particles.radius_min", {"\"3 mm\"", "\"4.5 mm\""}}, {"particles.radius_max", {"\"4 mm\"", "\"5 mm\""}}});
    CHECK(contains(pair, "--vary particles.radius_max: value \"4 mm\" refused (in particles.radius_min=\"4.5 mm\" particles.radius_max=\"4 mm\")"));
    CHECK(contains(pair, "radius_max: is smaller than radius_min"));
    // 200 discs do not fit a 30 mm box, 50 do: a value is judged with the others it runs with.
    CHECK(contains(refuse({{"container.width", {"\"30 mm\""}}}),
                   "--vary: the combination container.width=\"30 mm\" is refused: "));
    CHECK(refuse({{"container.width", {"\"30 mm\""}}, {"particles.count", {"50"}}}) == "(no error)");
    CHECK(refuse({{"contact.rolling_limit", {"0.5", "2.5"}}}) == "(no error)");
}

TEST_CASE("--emit: one shell line per run, every argument quoted")
{
    CHECK(shellLine({"/bin/orehold", "run", "it's.toml", "--set", "contact.slip_reset=\"spring\""}, "/r/a b") ==
          "mkdir -p '/r/a b' && '/bin/orehold' 'run' 'it'\\''s.toml' '--set' 'contact.slip_reset=\"spring\"' > '/r/a b/log.txt' 2>&1");
    const PlannedRun run = expandPlan({{"contact.rolling_limit", {"0.5"}}}, {2})[0];
    CHECK(childArgv("/bin/orehold", "/s.toml", run, "/nonexistent/d") ==
          std::vector<std::string>{"/bin/orehold", "run", "/s.toml", "--out", "/nonexistent/d", "--quiet", "--threads",
                                   "1", "--set", "contact.rolling_limit=0.5", "--set", "seed=2"});
}

TEST_CASE("the table: varied values, seed, outcome, every scalar result, expectations")
{
    const std::vector<Vary> vary = {{"contact.rolling_limit", {"0.5", "2.5"}}};
    const std::vector<PlannedRun> plan = expandPlan(vary, {1});
    std::vector<RunRecord> rows(2);
    rows[0].run = plan[0], rows[0].status = RunStatus::ok, rows[0].exit_code = 0, rows[0].wall_s = 1.5;
    rows[0].summary = fakeSummary(24.25, true);
    rows[1].run = plan[1], rows[1].status = RunStatus::failed, rows[1].exit_code = 3, rows[1].wall_s = 0.5;
    rows[1].message = "run failed: particle 7, step 12, \"overlap\"";
    const std::string csv = sweepCsv(vary, rows);
    const std::string header = csv.substr(0, csv.find('\n'));
    CHECK(header == "contact.rolling_limit,seed,status,exit_code,wall_s,loop_s,forecast_s,unsettled,message,particles,surface_fit.angle_deg,"
                    "walls.bottom.force_n_m.0,walls.bottom.force_n_m.1,walls.bottom.normal_force_n_m,expect:surface_fit.angle_deg");
    CHECK(contains(csv, "\n0.5,1,ok,0,1.5,1.25,0.75,settle layer 2; settle layer 3,,200,24.25,0.25,-12.5,12.5,pass\n"));
    CHECK(contains(csv, "\n2.5,1,failed,3,0.5,,,,\"run failed: particle 7, step 12, \"\"overlap\"\"\",,,,,,\n"));
    const nlohmann::json j = sweepJson("f.toml", vary, rows);
    CHECK(j["runs"].size() == 2);
    CHECK(j["runs"][0]["values"]["contact.rolling_limit"] == 0.5);
    CHECK(j["vary"][0]["values"][1] == 2.5);
    CHECK(j["runs"][0]["results"]["surface_fit.angle_deg"] == 24.25);
    CHECK(j["runs"][1]["status"] == "failed");
    CHECK(j["runs"][0]["forecast_s"] == 0.75);
    CHECK(j["runs"][1]["loop_s"].is_null());
    CHECK(j["runs"][0]["unsettled"] == nlohmann::json({"settle layer 2", "settle layer 3"}));
    CHECK(j["runs"][1]["unsettled"] == nlohmann::json::array());
    CHECK(j["runs"][1]["message"] == rows[1].message);
}

TEST_CASE("a run folder: finished when summary.json is complete, and else the log's last error")
{
    const fs::path dir = fs::temp_directory_path() / "orehold_sweep_folder";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const PlannedRun run = expandPlan({}, {4})[0];
    std::ofstream(dir / "log.txt") << "settle: t = 0.1 s\nrun failed: blow-up at step 9\nstopped\n\n";
    std::ofstream(dir / "summary.json") << "{\"results\": {\"particles\": 2";  // cut short
    RunRecord r = readRunFolder(run, dir.string());
    CHECK(r.status == RunStatus::missing);
    CHECK(r.message == "run failed: blow-up at step 9");
    std::ofstream(dir / "summary.json") << fakeSummary(20, false).dump();
    r = readRunFolder(run, dir.string());
    CHECK(r.status == RunStatus::expectation_failed);
    CHECK(r.wall_s == 1.5);
    CHECK(runTimeSeconds(r, "actual_s") == 1.25);
    CHECK(runTimeSeconds(r, "forecast_s") == 0.75);
    std::ofstream(dir / "summary.json") << fakeSummary(20, true).dump();
    CHECK(readRunFolder(run, dir.string()).status == RunStatus::ok);
    // A run started without a forecast writes "none": no number, and the row still reads.
    nlohmann::json resumed = fakeSummary(20, true);
    resumed["run_time"]["forecast_s"] = "none";
    std::ofstream(dir / "summary.json") << resumed.dump();
    r = readRunFolder(run, dir.string());
    CHECK(r.status == RunStatus::ok);
    CHECK(std::isnan(runTimeSeconds(r, "forecast_s")));
    CHECK(runTimeSeconds(r, "actual_s") == 1.25);
    CHECK(failureMessage("a\nb\n") == "b");
    fs::remove_all(dir);
}

TEST_CASE("the sweep's forecast: the runs' forecasts summed over the runs side by side, one calibration per combination")
{
    Forecast a, b, c;
    a.wall_s = 3, a.wall_longest_s = 9;
    b.wall_s = 5, b.wall_longest_s = 11;
    c.wall_s = 4, c.wall_longest_s = 4;
    const std::vector<Forecast> runs = {a, b, c};
    // Side by side: the fewest of the jobs, the cores and the runs.
    CHECK(sweepForecast(runs, 1, 2).wall_s == 12.0);
    CHECK(sweepForecast(runs, 2, 2).wall_s == 6.0);
    CHECK(sweepForecast(runs, 2, 2).longest_s == 12.0);
    CHECK(sweepForecast(runs, 4, 2).wall_s == 6.0);   // more jobs than cores
    CHECK(sweepForecast(runs, 8, 16).wall_s == 4.0);  // more cores than runs
    CHECK(sweepForecast({}, 2, 2).wall_s == 0.0);
    // Two values of the cap, two seeds each: the seeds share their values' calibration.
    const std::vector<PlannedRun> plan = expandPlan({{"contact.rolling_limit", {"0.5", "2.5"}}}, {1, 2});
    const SweepForecast f = forecastSweep(kSmallBox, plan, 2, 2);
    CHECK(f.calibrations == 2);
    CHECK(f.wall_s > 0);
    CHECK(f.longest_s > f.wall_s);  // small_box: settle_max 1 s against the 0.25 s expected
    CHECK(f.not_forecast == 0);
    // A run its limits refuse is left out of the forecast and counted; the sweep runs it and records the failure.
    const SweepForecast refused = forecastSweep(kSmallBox, expandPlan({{"output.max_disk_mb", {"0.01", "1000"}}}, {1, 2}), 1, 1);
    CHECK(refused.not_forecast == 2);
    CHECK(refused.wall_s > 0);
}
