#include "sweep/sweep_plan.h"

#include <cctype>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <set>
#include <toml++/toml.h>

#include "errors.h"
#include "scenario/scenario.h"

namespace oh {
namespace {

std::string trim(const std::string& s)
{
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// FNV-1a, 32 bits: stable across builds and machines (std::hash is not).
uint32_t fnv1a(const std::string& s)
{
    uint32_t h = 2166136261u;
    for (unsigned char c : s) h = (h ^ c) * 16777619u;
    return h;
}

std::string assignment(const std::pair<std::string, std::string>& kv) { return kv.first + "=" + kv.second; }

} // namespace

Vary parseVary(const std::string& option)
{
    const size_t eq = option.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(fmt::format("--vary '{}': expected key=v1,v2,... e.g. --vary 'contact.friction_particle=\"20 deg\",\"30 deg\"'", option));
    Vary v{trim(option.substr(0, eq)), {}};
    const std::string list = option.substr(eq + 1);
    int depth = 0;
    char quote = 0;
    std::string cur;
    for (char c : list) {
        if (quote) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',' && depth == 0) {
            v.values.push_back(trim(cur));
            cur.clear();
            continue;
        }
        cur += c;
    }
    if (quote || depth != 0) throw InputError(fmt::format("--vary {}: unbalanced quotes or brackets in '{}'", v.key, list));
    v.values.push_back(trim(cur));
    for (const std::string& value : v.values)
        if (value.empty()) throw InputError(fmt::format("--vary {}: an empty value in '{}'", v.key, list));
    return v;
}

std::string runDirName(const std::vector<std::pair<std::string, std::string>>& sets, long long seed)
{
    std::string exact, name;
    for (const auto& kv : sets) {
        exact += assignment(kv) + "\n";
        if (!name.empty()) name += "_";
        for (char c : assignment(kv))
            if (std::isalnum(static_cast<unsigned char>(c)) || std::string("._=+-").find(c) != std::string::npos) name += c;
    }
    return fmt::format("{}{}seed{}_{:08x}", name, name.empty() ? "" : "_", seed, fnv1a(exact));
}

std::vector<PlannedRun> expandPlan(const std::vector<Vary>& vary, const std::vector<long long>& seeds)
{
    std::set<std::string> keys;
    for (const Vary& v : vary) {
        if (v.key == "seed") throw InputError("--vary seed: use --seeds N (runs seeds 1 to N)");
        if (!keys.insert(v.key).second) throw InputError(fmt::format("--vary {}: given twice", v.key));
    }
    std::vector<std::vector<std::pair<std::string, std::string>>> combos = {{}};
    for (const Vary& v : vary) {
        std::vector<std::vector<std::pair<std::string, std::string>>> next;
        for (const auto& c : combos)
            for (const std::string& value : v.values) {
                next.push_back(c);
                next.back().emplace_back(v.key, value);
            }
        combos = std::move(next);
    }
    std::vector<PlannedRun> plan;
    for (const auto& c : combos)
        for (long long s : seeds)
            plan.push_back({c, s, runDirName(c, s)});
    return plan;
}

nlohmann::json displayValue(const std::string& toml_value)
{
    try {
        const toml::table t = toml::parse("v = " + toml_value);
        const toml::node& v = *t.get("v");
        if (v.is_string()) return *v.value<std::string>();
        if (v.is_integer()) return *v.value<int64_t>();
        if (v.is_floating_point()) return *v.value<double>();
        if (v.is_boolean()) return *v.value<bool>();
    } catch (const toml::parse_error&) {
    }
    return toml_value;
}

std::vector<std::string> runSets(const PlannedRun& r)
{
    std::vector<std::string> sets;
    for (const auto& kv : r.sets) sets.push_back(assignment(kv));
    sets.push_back(fmt::format("seed={}", r.seed));
    return sets;
}

void validatePlan(const std::string& file, const std::vector<PlannedRun>& plan)
{
    std::set<std::string> seen;
    for (const PlannedRun& r : plan) {
        std::vector<std::string> sets;
        for (const auto& kv : r.sets) sets.push_back(assignment(kv));
        const std::string combination = fmt::format("{}", fmt::join(sets, " "));
        if (!seen.insert(combination).second) continue;  // another seed of a checked one
        try {
            loadScenario(file, sets);
        } catch (const InputError& e) {
            // The loader names a --set key it refuses; a value may also be refused only together
            // with the others (a width too small for the count), then the combination is named.
            const std::string msg = e.what();
            for (const auto& [key, value] : r.sets)
                if (msg.find("(--set): " + key + ":") != std::string::npos)
                    throw InputError(fmt::format("--vary {}: value {} refused{}: {}", key, value,
                                                 r.sets.size() > 1 ? " (in " + combination + ")" : "", msg));
            throw InputError(fmt::format("--vary: the combination {} is refused: {}", combination, msg));
        }
    }
}

} // namespace oh
