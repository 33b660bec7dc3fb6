#pragma once
// Runs a scenario file into a folder, as `orehold run` does but in the test's process, and reads
// its results back.
#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "run/runner.h"
#include "scenario/scenario.h"
#include "small_box.h"

/// summary.json's results of the run of `file` into dir (resumed from its checkpoint when resume),
/// quiet; null when it stopped at stop_at_s or exited with an error code. threads 0: all cores.
inline nlohmann::json runResults(const std::string& file, const std::filesystem::path& dir, double stop_at_s = INFINITY,
                                 bool resume = false, int threads = 0)
{
    oh::RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    opt.stop_at_s = stop_at_s;
    opt.threads = threads;
    const oh::ScenarioDef sc = oh::loadScenario(file, {});
    const int rc = resume ? oh::Runner::resume(sc, opt).run() : oh::Runner(sc, opt).run();
    if (rc != 0) return nullptr;
    return nlohmann::json::parse(slurp(dir / "summary.json"))["results"];
}
