#pragma once
// A sweep's table: one row per run with the varied values, the seed, the run's outcome and every
// scalar result of its summary.json; sweep.csv and sweep.json say the same.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_plan.h"

namespace oh {

enum class RunStatus { ok, expectation_failed, failed, interrupted, missing };
const char* statusName(RunStatus s);

struct RunRecord {
    PlannedRun run;
    RunStatus status = RunStatus::missing;
    int exit_code = -1;           ///< -1: not known (a run that never finished, seen by --collect)
    double wall_s = NAN;          ///< the run's own timings.wall_seconds, else the process's wall time
    std::string message;          ///< why a run failed: the last error line of its log.txt
    nlohmann::json summary;       ///< summary.json, null while the run has none
};

/// The folder's outcome as it lies on disk: finished when summary.json is complete (it is written
/// atomically, last), then ok (exit code 0) or expectation_failed (5) from its expectations; missing otherwise,
/// with the last error line of log.txt as the message.
RunRecord readRunFolder(const PlannedRun& run, const std::string& dir);

/// A number of the run's summary.json `run_time`, s: "actual_s" (its time loop's wall time) or
/// "forecast_s" (its own forecast of that). NAN without a summary, or where the run wrote "none"
/// (a run started without a forecast).
double runTimeSeconds(const RunRecord& r, const char* key);

/// The settle phases of the run that settle_max ended unsettled, by name ("settle layer 3"), from
/// its summary.json `timings.settle`; none without a summary.
std::vector<std::string> unsettledPhases(const RunRecord& r);

/// The last line of a log that says what went wrong ("run failed: ...", "error: ..."), else its
/// last non-empty line.
std::string failureMessage(const std::string& log_text);

/// Every number and boolean of summary.json's results as (dotted key, value), in order; array
/// elements of objects are named by their "name" ("walls.bottom.normal_force_n_m"), others by
/// index ("surface_fit.x_range_m.0"), the keys [[expect]] accepts.
std::vector<std::pair<std::string, nlohmann::json>> flattenResults(const nlohmann::json& results);

std::string sweepCsv(const std::vector<Vary>& vary, const std::vector<RunRecord>& rows);
nlohmann::json sweepJson(const std::string& file, const std::vector<Vary>& vary, const std::vector<RunRecord>& rows);

} // namespace oh
