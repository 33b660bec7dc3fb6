#pragma once
// Expectations in a scenario ([[expect]]): a result of summary.json that must lie in a range, for
// headless regression runs. `orehold run` checks them at the end and exits with
// kExpectationFailedExit when one fails; `orehold sweep` records the outcome per run.
#include "errors.h"
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace oh {

class Section;

/// Exit code of a run that finished but missed one of its expectations.
constexpr int kExpectationFailedExit = exit_expectation_failed;

struct ExpectDef {
    std::string key;         ///< dotted path under summary.json's "results", e.g. "surface_fit.angle_deg"
    double min = -INFINITY;  ///< inclusive bounds; value +- tolerance is turned into these
    double max = INFINITY;
    std::string where;       ///< "file:line" of the [[expect]] table, for messages
};

struct ExpectOutcome {
    ExpectDef def;
    double value = NAN;      ///< NaN when the key is missing or not a number
    bool passed = false;
};

/// Reads the [[expect]] tables of a scenario (top.sections("expect")). `walls` are the container's wall names, so that
/// "walls.<name>.<field>" can be checked before the run. Throws InputError naming file and line.
std::vector<ExpectDef> readExpectations(std::vector<Section> tables, const std::vector<std::string>& walls);

/// The top-level keys of summary.json's "results" that an expectation may start with (the
/// runner writes exactly these; a test holds the two together).
const std::vector<std::string>& resultKeys();

/// The number at a dotted path in `results`: object keys, array indices, or the "name" of an
/// element of an array of objects ("walls.bottom.normal_force_n_m"). Null when absent.
nlohmann::json resultAt(const nlohmann::json& results, const std::string& key);

std::vector<ExpectOutcome> checkExpectations(const std::vector<ExpectDef>& defs, const nlohmann::json& results);

/// The expectations as the scenario echo in summary.json carries them: key, min, max, where.
nlohmann::json expectDefsJson(const std::vector<ExpectDef>& defs);
/// The outcomes as summary.json's results carry them: the same plus value and passed.
nlohmann::json expectationsJson(const std::vector<ExpectOutcome>& outcomes);

/// One line per outcome: "expect surface_fit.angle_deg = 24.1 in [20, 30]: pass".
std::string describe(const ExpectOutcome& o);

} // namespace oh
