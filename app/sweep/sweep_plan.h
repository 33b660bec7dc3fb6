#pragma once
// A sweep's plan: the --vary options parsed, every combination of their values times the seeds,
// each with its own run folder, and all of it checked with the scenario loader before anything runs.
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace oh {

/// One --vary option: key=v1,v2,... (values in TOML syntax, as for --set).
struct Vary {
    std::string key;
    std::vector<std::string> values;
};

/// One run of the sweep.
struct PlannedRun {
    std::vector<std::pair<std::string, std::string>> sets;  ///< key, TOML value: one per Vary
    long long seed = 1;
    std::string dir;         ///< folder name under the sweep's --out, from the values and the seed
};

/// Parses "key=v1,v2,...". Commas inside quotes or brackets belong to the value
/// (contact.friction_particle="20 deg","30 deg"; particles.radii=["3 mm","4 mm"],["5 mm"]).
/// Throws InputError naming the option.
Vary parseVary(const std::string& option);

/// Every combination of the values (the first --vary varies slowest, the seed fastest) times
/// the seeds. Refuses a key given twice, and `seed`.
std::vector<PlannedRun> expandPlan(const std::vector<Vary>& vary, const std::vector<long long>& seeds);

/// Loads the scenario once per combination, as `orehold check` would: a value is judged with the
/// others it runs with. Throws InputError naming the key and value the loader refused, else
/// the combination.
void validatePlan(const std::string& file, const std::vector<PlannedRun>& plan);

/// A --vary value as the table shows it: a TOML number, boolean or string as JSON ("20 deg"
/// without its quotes), anything else (an array) as its text.
nlohmann::json displayValue(const std::string& toml_value);

/// The --set strings of a run, seed included.
std::vector<std::string> runSets(const PlannedRun& r);

/// A folder name that says the values: "contact.friction_particle=20deg_seed1". Characters
/// outside [A-Za-z0-9._=+-] are dropped, and then a hash of the exact text is appended so that two
/// values never share a folder.
std::string runDirName(const std::vector<std::pair<std::string, std::string>>& sets, long long seed);

} // namespace oh
