// procedure.start_from: a run that begins from another run's fill_state.bin goes on bit for bit
// as the run that filled and went on, though the two scenarios differ after the fill (a static
// run's fill, a tilt run's events); a fill of another scenario is refused naming the key.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "errors.h"
#include "fuzz/checkpoint_cases.h"
#include "run/fill_state.h"
#include "run/forecast.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "small_box.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const char* name)
{
    const fs::path d = fs::temp_directory_path() / fmt::format("{}_{}", name, getpid());
    fs::remove_all(d);
    return d;
}

// The small box filled in two layers, then (for the tilt runs) tilted 5 deg by its walls.
// No [[expect]]: the small box's are for the upright box. A frame at every settle check, so that
// one falls on the step the fill ends.
const std::vector<std::string> kLayers = {"particles.fill=\"layers\"", "particles.layers=2", "expect=[]",
                                          "output.frame_every=\"0.01 s\""};
const std::string kTilt = R"(procedure.events=[{type="tilt", angle="5 deg", duration="0.1 s", method="walls"}])";

std::vector<std::string> with(std::vector<std::string> sets, const std::vector<std::string>& more)
{
    sets.insert(sets.end(), more.begin(), more.end());
    return sets;
}

int run(const fs::path& dir, const std::vector<std::string>& sets)
{
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    return Runner(loadScenario(kSmallBox, sets), opt).run();
}

nlohmann::json summary(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "summary.json")); }

/// The times of the frames in particles.pvd.
std::vector<double> frameTimes(const fs::path& dir)
{
    std::vector<double> t;
    const std::string pvd = slurp(dir / "particles.pvd");
    for (size_t at = pvd.find("timestep=\""); at != std::string::npos; at = pvd.find("timestep=\"", at + 1))
        t.push_back(std::stod(pvd.substr(at + 10)));
    return t;
}

/// The static run that leaves its fill behind (once per test process).
const fs::path& staticFill()
{
    static const fs::path dir = [] {
        const fs::path d = freshDir("orehold_fill_static");
        REQUIRE(run(d, with(kLayers, {"output.fill_state=true"})) == 0);
        REQUIRE(fs::exists(d / kFillStateFile));
        return d;
    }();
    return dir;
}

std::string startFrom(const fs::path& dir) { return fmt::format("procedure.start_from=\"{}\"", dir.string()); }

/// The InputError's message of a tilt run started from the static fill with `sets`, or "ran".
std::string refusal(const std::vector<std::string>& sets)
{
    try {
        run(freshDir("orehold_fill_refused"), with(with(kLayers, {kTilt, startFrom(staticFill())}), sets));
    } catch (const InputError& e) {
        return e.what();
    }
    return "ran";
}

} // namespace

TEST_CASE("fill state: a tilt begun from a static run's fill is bit for bit the tilt run that filled itself")
{
    const fs::path whole = freshDir("orehold_fill_whole"), from = freshDir("orehold_fill_from");
    REQUIRE(run(whole, with(kLayers, {kTilt})) == 0);
    REQUIRE(run(from, with(kLayers, {kTilt, startFrom(staticFill())})) == 0);
    for (const char* f : {"particles.csv", "walls.csv", "series.csv", "surface.csv"})
        CHECK_MESSAGE(slurp(whole / f) == slurp(from / f), f);
    const nlohmann::json w = summary(whole), s = summary(from);
    CHECK(w["results"] == s["results"]);
    // Its own steps only: those after the fill (the fill's are in the static run's summary).
    const double dt = w["timings"]["simulated_s"].get<double>() / w["timings"]["steps"].get<double>();
    const double after_fill = (w["timings"]["simulated_s"].get<double>() - w["timings"]["events_start_s"].get<double>()) / dt;
    CHECK(std::abs(s["timings"]["steps"].get<double>() - after_fill) <= 1.0);
    CHECK(s["timings"]["steps"].get<double>() < 0.8 * w["timings"]["steps"].get<double>());
    // Its frames are the whole run's from the fill's end on, that step's included.
    const double t0 = w["timings"]["events_start_s"].get<double>();
    std::vector<double> later;
    for (double t : frameTimes(whole))
        if (t >= t0 - 1e-9) later.push_back(t);
    CHECK(frameTimes(from) == later);
    REQUIRE(!later.empty());
    CHECK(std::abs(later.front() - t0) < 1e-9);
}

TEST_CASE("fill state: with other series columns the run still matches, its series beginning after the fill")
{
    const fs::path whole = freshDir("orehold_fill_whole_shift"), from = freshDir("orehold_fill_from_shift");
    REQUIRE(run(whole, with(kLayers, {kTilt, "shift.detect=true"})) == 0);
    REQUIRE(run(from, with(kLayers, {kTilt, "shift.detect=true", startFrom(staticFill())})) == 0);
    CHECK(slurp(whole / "walls.csv") == slurp(from / "walls.csv"));
    const std::string series = slurp(from / "series.csv");
    const std::string whole_series = slurp(whole / "series.csv");
    REQUIRE(series.size() < whole_series.size());
    // Every row it has is the whole run's row at the same time (its tail).
    CHECK(whole_series.compare(whole_series.size() - (series.size() - series.find('\n') - 1), std::string::npos,
                               series.substr(series.find('\n') + 1)) == 0);
}

TEST_CASE("fill state: a fill of another scenario is refused, naming the key that differs")
{
    const std::string count = refusal({"particles.count=150"});
    CHECK_MESSAGE(count.find("particles.count: 200 in the fill, 150 here") != std::string::npos, count);
    CHECK_MESSAGE(count.find("only the keys that act after the fill may differ") != std::string::npos, count);
    const std::string seed = refusal({"seed=4"});
    CHECK_MESSAGE(seed.find("seed: 3 in the fill, 4 here") != std::string::npos, seed);
    const std::string friction = refusal({"contact.friction_particle=\"20 deg\""});
    CHECK_MESSAGE(friction.find("contact.friction_particle") != std::string::npos, friction);
    // After the fill anything goes: another window, another title, no pictures.
    CHECK(refusal({"sensors.window=\"0.02 s\"", "title=\"another\"", "output.vtk=false"}) == "ran");
}

TEST_CASE("fill state: a sealed fill whose run clock awaits a time that never comes, or whose scenario record is garbled, is refused")
{
    // The payload: the fill's scenario as a string (its length, its bytes), then the run clock.
    const std::string file = slurp(staticFill() / kFillStateFile);
    std::string payload = file.substr(kCheckpointHeaderBytes);
    uint64_t stamp_bytes = 0;
    std::memcpy(&stamp_bytes, payload.data(), sizeof stamp_bytes);
    const double never = 1e300;
    std::memcpy(payload.data() + 8 + stamp_bytes + offsetof(RunClock, next_series_s), &never, sizeof never);
    const fs::path bad = freshDir("orehold_fill_bad_clock");
    fs::create_directories(bad);
    std::ofstream(bad / kFillStateFile, std::ios::binary)
        << sealCheckpoint(payload, {checkpointLayout(), fnv1a64(payload.substr(8, stamp_bytes))});
    std::string msg = "ran";
    try {
        run(freshDir("orehold_fill_from_bad"), with(kLayers, {kTilt, startFrom(bad)}));
    } catch (const InputError& e) {
        msg = e.what();
    }
    CHECK_MESSAGE(msg.find("fill_state.bin: run clock: next_series_s = 1e+300 out of range") != std::string::npos, msg);

    // Its record of the scenario garbled: refused as input, not an internal error.
    payload[8] = 'x';
    std::ofstream(bad / kFillStateFile, std::ios::binary | std::ios::trunc) << sealCheckpoint(payload, {checkpointLayout(), 0});
    msg = "ran";
    try {
        run(freshDir("orehold_fill_from_bad"), with(kLayers, {kTilt, startFrom(bad)}));
    } catch (const InputError& e) {
        msg = e.what();
    }
    CHECK_MESSAGE(msg.find("fill_state.bin: not a fill state (its record of the scenario is not JSON)") != std::string::npos, msg);
}

TEST_CASE("fill state: a record of the scenario that is no JSON object, or an empty one, is named as the difference")
{
    const nlohmann::json here = {{"seed", 1}, {"particles", {{"count", 200}}}};
    // Before: flatten() keys the root "", and naming it as a path threw std::out_of_range.
    CHECK(differences(9, here) ==
          "the record: 9 in the fill, absent here; particles.count: absent in the fill, 200 here; seed: absent in the fill, 1 here");
    CHECK(differences(nlohmann::json::object(), here).find("the record: null in the fill, absent here; ") == 0);
    CHECK(differences(here, here).empty());
}

TEST_CASE("fill state: the fuzzer's findings are refused (tests/fuzz_regressions/fill_state, as fuzz/fuzz_fill_state.cpp)")
{
    const fs::path from = freshDir("orehold_fill_findings");
    fs::create_directories(from);
    std::ofstream(from / kFillStateFile);  // the scenario reader wants start_from to exist
    const std::vector<ScenarioDef> starts = fuzzCaseScenarios({startFrom(from)});
    int files = 0;
    for (const auto& e : fs::directory_iterator(std::string(OREHOLD_SOURCE_DIR) + "/tests/fuzz_regressions/fill_state")) {
        const std::string input = slurp(e.path());
        REQUIRE(!input.empty());
        const ScenarioDef& sc = starts[fuzzCheckpointIndex(uint8_t(input[0]))];
        std::ofstream(from / kFillStateFile, std::ios::binary | std::ios::trunc) << fuzzInputFile(input, fillStateStamp(sc));
        RunOptions opt;
        opt.out_dir = freshDir("orehold_fill_finding_run").string();
        opt.quiet = true;
        CHECK_THROWS_AS_MESSAGE(Runner(sc, opt), InputError, e.path().string());
        ++files;
    }
    CHECK(files >= 1);
}

TEST_CASE("fill state: a missing file is refused when the scenario is read, naming the key")
{
    std::string msg;
    try {
        loadScenario(kSmallBox, {"procedure.start_from=\"/nonexistent/run\""});
    } catch (const InputError& e) {
        msg = e.what();
    }
    CHECK_MESSAGE(msg.find("procedure.start_from") != std::string::npos, msg);
    CHECK_MESSAGE(msg.find("/nonexistent/run: no such file") != std::string::npos, msg);
}

TEST_CASE("fill state: start_from written in a scenario file is relative to that file; its forecast prices no fill")
{
    const fs::path dir = freshDir("orehold_fill_relative");
    fs::create_directories(dir / "static");
    fs::copy_file(staticFill() / kFillStateFile, dir / "static" / kFillStateFile);
    std::ofstream(dir / "tilt.toml") << fmt::format("base = \"{}\"\n[procedure]\nstart_from = \"static\"\n", kSmallBox);
    const ScenarioDef sc = loadScenario((dir / "tilt.toml").string(), with(kLayers, {kTilt}));
    CHECK(sc.procedure.start_from == (dir / "static" / kFillStateFile).string());
    const std::vector<ForecastPhase> phases = forecastPhases(sc, 200);
    REQUIRE(!phases.empty());
    CHECK(phases.front().name == "events");
    CHECK(forecastPhases(loadScenario(kSmallBox, kLayers), 200).front().name == "settle layer 1");
}
