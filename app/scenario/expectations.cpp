#include "scenario/expectations.h"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "scenario/toml_reader.h"

namespace oh {
namespace {

std::vector<std::string> splitDots(const std::string& key)
{
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
        parts.push_back(key.substr(start, dot - start));
    parts.push_back(key.substr(start));
    return parts;
}

bool isIndex(const std::string& s) { return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }); }

std::string fmtBound(double v) { return fmt::format("{:.6g}", v); }

} // namespace

const std::vector<std::string>& resultKeys()
{
    static const std::vector<std::string> keys = {
        "particles", "removed_particles", "total_mass_kg_m", "weight_n_m", "surface_height_m", "bulk_density_kg_m3",
        "walls", "force_balance", "kinetic_energy_j_m", "surface_fit", "surface_sampled", "window_s",
        "janssen",   // box containers only
        "rule", "cargo", "trim", "pour",  // rule: boxes and holds; pour: fill = pour only
        "shift_onset_deg", "shift_onset_s", "shift_moved_fraction", "shift_displacement_limit_m",
        "shift_criterion",   // shift_*: with [shift] detect = true
        "pressure_history",  // with a [motion]
        "energy"};           // with output.energy = true
    return keys;
}

std::vector<ExpectDef> readExpectations(std::vector<Section> tables, const std::vector<std::string>& walls)
{
    std::vector<ExpectDef> out;
    for (Section& e : tables) {
        ExpectDef d;
        d.where = e.location();
        d.key = e.text("key", "");
        const std::vector<std::string> parts = splitDots(d.key);
        if (d.key.empty() || std::find(parts.begin(), parts.end(), "") != parts.end())
            e.fail("key", "expected a dotted path under summary.json's results, e.g. \"surface_fit.angle_deg\"");
        const auto& known = resultKeys();
        if (std::find(known.begin(), known.end(), parts[0]) == known.end())
            e.fail("key", fmt::format("\"{}\": no result \"{}\" (allowed: {})", d.key, parts[0], fmt::join(known, ", ")));
        if (parts[0] == "walls" &&
            (parts.size() < 3 || (std::find(walls.begin(), walls.end(), parts[1]) == walls.end() &&
                                  !(isIndex(parts[1]) && std::stoul(parts[1]) < walls.size()))))
            e.fail("key", fmt::format("\"{}\": expected walls.<wall>.<field> with <wall> one of {}", d.key, fmt::join(walls, ", ")));
        const bool range = e.has("min") || e.has("max"), reference = e.has("value") || e.has("tolerance");
        if (range == reference)
            e.fail("key", "give min and/or max, or value with tolerance");
        if (reference) {
            if (!e.has("value") || !e.has("tolerance")) e.fail(e.has("value") ? "tolerance" : "value", "value and tolerance go together");
            const double v = e.number("value", 0, -1e300, 1e300, "a finite number");
            const double tol = e.number("tolerance", 0, 0, 1e300, ">= 0");
            d.min = v - tol, d.max = v + tol;
        } else {
            d.min = e.number("min", d.min, -1e300, 1e300, "a finite number");
            d.max = e.number("max", d.max, -1e300, 1e300, "a finite number");
            if (d.max < d.min) e.fail("max", fmt::format("{} is below min = {}", d.max, d.min));
        }
        e.finish();
        out.push_back(d);
    }
    return out;
}

nlohmann::json resultAt(const nlohmann::json& results, const std::string& key)
{
    const nlohmann::json* node = &results;
    for (const std::string& part : splitDots(key)) {
        const nlohmann::json* next = nullptr;
        if (node->is_object() && node->contains(part)) {
            next = &(*node)[part];
        } else if (node->is_array()) {
            if (isIndex(part) && std::stoul(part) < node->size()) next = &(*node)[std::stoul(part)];
            for (const nlohmann::json& el : *node)
                if (!next && el.is_object() && el.value("name", "") == part) next = &el;
        }
        if (!next) return nullptr;
        node = next;
    }
    return *node;
}

std::vector<ExpectOutcome> checkExpectations(const std::vector<ExpectDef>& defs, const nlohmann::json& results)
{
    std::vector<ExpectOutcome> out;
    for (const ExpectDef& d : defs) {
        ExpectOutcome o;
        o.def = d;
        const nlohmann::json v = resultAt(results, d.key);
        if (v.is_number()) o.value = v.get<double>();
        o.passed = o.value >= d.min && o.value <= d.max;  // NaN fails
        out.push_back(o);
    }
    return out;
}

nlohmann::json expectDefsJson(const std::vector<ExpectDef>& defs)
{
    const auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json a = nlohmann::json::array();
    for (const ExpectDef& d : defs) a.push_back({{"key", d.key}, {"min", finite(d.min)}, {"max", finite(d.max)}, {"where", d.where}});
    return a;
}

nlohmann::json expectationsJson(const std::vector<ExpectOutcome>& outcomes)
{
    std::vector<ExpectDef> defs;
    for (const ExpectOutcome& o : outcomes) defs.push_back(o.def);
    nlohmann::json a = expectDefsJson(defs);
    for (size_t k = 0; k < outcomes.size(); ++k) {
        a[k]["value"] = std::isnan(outcomes[k].value) ? nlohmann::json(nullptr) : nlohmann::json(outcomes[k].value);
        a[k]["passed"] = outcomes[k].passed;
    }
    return a;
}

std::string describe(const ExpectOutcome& o)
{
    const std::string value = std::isnan(o.value) ? "(not a number in summary.json)" : fmt::format("{:.6g}", o.value);
    return fmt::format("expect {} = {} in [{}, {}]: {}", o.def.key, value, fmtBound(o.def.min), fmtBound(o.def.max),
                       o.passed ? "pass" : "FAIL");
}

} // namespace oh
