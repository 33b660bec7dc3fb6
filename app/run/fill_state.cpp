#include "run/fill_state.h"

#include <fmt/format.h>
#include <set>

namespace oh {

const char* const kAfterFillKeys[] = {
    "/title", "/file", "/expect", "/procedure/events", "/procedure/run_after_s", "/procedure/end",
    "/procedure/start_from", "/sensors", "/motion", "/shift", "/rules", "/output/vtk", "/output/pictures",
    "/output/color_by", "/output/progress_every_s", "/output/max_disk_mb", "/output/fill_state", nullptr};

nlohmann::json fillStamp(const ScenarioDef& sc)
{
    nlohmann::json j = scenarioJson(sc);
    for (const char* const* k = kAfterFillKeys; *k; ++k) {
        const nlohmann::json::json_pointer p(*k);
        if (j.contains(p)) j[p.parent_pointer()].erase(p.back());
    }
    return j;
}

std::string differences(const nlohmann::json& fill, const nlohmann::json& here)
{
    constexpr int kNamed = 4;
    const nlohmann::json a = fill.flatten(), b = here.flatten();
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    std::string out;
    int n = 0;
    for (const std::string& k : keys) {
        const auto x = a.find(k), y = b.find(k);
        if (x != a.end() && y != b.end() && *x == *y) continue;
        if (n++ >= kNamed) continue;
        // The root's key is "" where a record is no object, or an empty one (found by fuzzing).
        std::string dotted = k.empty() ? "the record" : k.substr(1);
        for (char& c : dotted) c = c == '/' ? '.' : c;
        out += fmt::format("{}{}: {} in the fill, {} here", out.empty() ? "" : "; ", dotted,
                           x == a.end() ? "absent" : x->dump(), y == b.end() ? "absent" : y->dump());
    }
    if (n > kNamed) out += fmt::format("; and {} more", n - kNamed);
    return out;
}

} // namespace oh
