#include "sweep/sweep_table.h"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>

#include "scenario/expectations.h"

namespace oh {
namespace {

void flattenInto(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, nlohmann::json>>& out)
{
    const auto child = [&](const std::string& k) { return prefix.empty() ? k : prefix + "." + k; };
    if (j.is_object()) {
        for (const auto& [k, v] : j.items()) flattenInto(v, child(k), out);
    } else if (j.is_array()) {
        for (size_t i = 0; i < j.size(); ++i)
            flattenInto(j[i], child(j[i].is_object() && j[i].contains("name") ? j[i]["name"].get<std::string>() : std::to_string(i)), out);
    } else if (j.is_number() || j.is_boolean()) {
        out.emplace_back(prefix, j);
    }
}

std::string csvField(const std::string& s)
{
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string cell(const nlohmann::json& v)
{
    if (v.is_null()) return "";
    if (v.is_number_float()) return fmt::format("{}", v.get<double>());  // shortest exact form
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

nlohmann::json numberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// The columns every row has, then the result and expectation columns in order of first appearance.
struct Columns {
    std::vector<std::string> results, expects;
};

Columns columnsOf(const std::vector<RunRecord>& rows)
{
    Columns c;
    std::map<std::string, bool> seen_r, seen_e;
    for (const RunRecord& r : rows) {
        if (r.summary.is_null()) continue;
        for (const auto& [k, v] : flattenResults(r.summary["results"]))
            if (!seen_r[k]) seen_r[k] = true, c.results.push_back(k);
        for (const auto& e : r.summary.value("expectations", nlohmann::json::array()))
            if (!seen_e[e["key"].get<std::string>()]) seen_e[e["key"].get<std::string>()] = true, c.expects.push_back(e["key"]);
    }
    return c;
}

/// "pass"/"fail" per expectation key of a run, empty where it has none.
std::map<std::string, std::string> expectOutcomes(const RunRecord& r)
{
    std::map<std::string, std::string> out;
    if (r.summary.is_null()) return out;
    for (const auto& e : r.summary.value("expectations", nlohmann::json::array()))
        out[e["key"].get<std::string>()] = e["passed"].get<bool>() ? "pass" : "fail";
    return out;
}

} // namespace

const char* statusName(RunStatus s)
{
    switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::expectation_failed: return "expectation_failed";
    case RunStatus::failed: return "failed";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::missing: return "missing";
    }
    return "?";
}

std::string failureMessage(const std::string& log_text)
{
    std::istringstream in(log_text);
    std::string line, last, last_error;
    while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        last = line;
        if (line.rfind("run failed:", 0) == 0 || line.rfind("error:", 0) == 0) last_error = line;
    }
    return last_error.empty() ? last : last_error;
}

RunRecord readRunFolder(const PlannedRun& run, const std::string& dir)
{
    namespace fs = std::filesystem;
    RunRecord r;
    r.run = run;
    std::ifstream summary(fs::path(dir) / "summary.json");
    if (summary) {
        const nlohmann::json j = nlohmann::json::parse(summary, nullptr, false);
        if (!j.is_discarded() && j.contains("results")) r.summary = j;
    }
    if (r.summary.is_null()) {
        std::ifstream log(fs::path(dir) / "log.txt");
        std::ostringstream text;
        text << log.rdbuf();
        r.message = failureMessage(text.str());
        return r;
    }
    r.status = RunStatus::ok;
    for (const auto& e : r.summary.value("expectations", nlohmann::json::array()))
        if (!e["passed"].get<bool>()) r.status = RunStatus::expectation_failed;
    r.exit_code = r.status == RunStatus::ok ? 0 : kExpectationFailedExit;  // what `orehold run` returned
    r.wall_s = r.summary["timings"].value("wall_seconds", NAN);
    return r;
}

double runTimeSeconds(const RunRecord& r, const char* key)
{
    if (!r.summary.is_object() || !r.summary.contains("run_time")) return NAN;
    const nlohmann::json& run_time = r.summary["run_time"];
    return run_time.contains(key) && run_time[key].is_number() ? run_time[key].get<double>() : NAN;
}

std::vector<std::string> unsettledPhases(const RunRecord& r)
{
    std::vector<std::string> out;
    if (!r.summary.is_object() || !r.summary.contains("timings") || !r.summary["timings"].contains("settle")) return out;
    for (const nlohmann::json& phase : r.summary["timings"]["settle"])
        if (!phase.value("settled", true)) out.push_back(phase.value("phase", std::string()));
    return out;
}

std::vector<std::pair<std::string, nlohmann::json>> flattenResults(const nlohmann::json& results)
{
    std::vector<std::pair<std::string, nlohmann::json>> out;
    flattenInto(results, "", out);
    return out;
}

std::string sweepCsv(const std::vector<Vary>& vary, const std::vector<RunRecord>& rows)
{
    const Columns c = columnsOf(rows);
    std::vector<std::string> header;
    for (const Vary& v : vary) header.push_back(v.key);
    for (const char* h : {"seed", "status", "exit_code", "wall_s", "loop_s", "forecast_s", "unsettled", "message"}) header.push_back(h);
    for (const std::string& k : c.results) header.push_back(k);
    for (const std::string& k : c.expects) header.push_back("expect:" + k);
    std::string out;
    for (size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + csvField(header[i]);
    out += "\n";
    for (const RunRecord& r : rows) {
        std::vector<std::string> f;
        for (const auto& kv : r.run.sets) f.push_back(cell(displayValue(kv.second)));
        f.push_back(std::to_string(r.run.seed));
        f.push_back(statusName(r.status));
        f.push_back(r.exit_code >= 0 ? std::to_string(r.exit_code) : "");
        for (const double s : {r.wall_s, runTimeSeconds(r, "actual_s"), runTimeSeconds(r, "forecast_s")}) f.push_back(cell(numberOrNull(s)));
        f.push_back(fmt::format("{}", fmt::join(unsettledPhases(r), "; ")));
        f.push_back(r.message);
        std::map<std::string, nlohmann::json> res;
        if (!r.summary.is_null())
            for (auto& [k, v] : flattenResults(r.summary["results"])) res[k] = v;
        for (const std::string& k : c.results) f.push_back(res.count(k) ? cell(res[k]) : "");
        std::map<std::string, std::string> ex = expectOutcomes(r);
        for (const std::string& k : c.expects) f.push_back(ex[k]);
        for (size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + csvField(f[i]);
        out += "\n";
    }
    return out;
}

nlohmann::json sweepJson(const std::string& file, const std::vector<Vary>& vary, const std::vector<RunRecord>& rows)
{
    nlohmann::json v = nlohmann::json::array(), runs = nlohmann::json::array();
    for (const Vary& x : vary) {
        nlohmann::json values = nlohmann::json::array();
        for (const std::string& s : x.values) values.push_back(displayValue(s));
        v.push_back({{"key", x.key}, {"values", values}});
    }
    for (const RunRecord& r : rows) {
        nlohmann::json values = nlohmann::json::object(), results = nlohmann::json::object();
        for (const auto& kv : r.run.sets) values[kv.first] = displayValue(kv.second);
        if (!r.summary.is_null())
            for (auto& [k, x] : flattenResults(r.summary["results"])) results[k] = x;
        runs.push_back({{"values", values}, {"seed", r.run.seed}, {"dir", r.run.dir}, {"status", statusName(r.status)},
                        {"exit_code", r.exit_code >= 0 ? nlohmann::json(r.exit_code) : nlohmann::json(nullptr)},
                        {"wall_s", numberOrNull(r.wall_s)}, {"loop_s", numberOrNull(runTimeSeconds(r, "actual_s"))},
                        {"forecast_s", numberOrNull(runTimeSeconds(r, "forecast_s"))}, {"unsettled", unsettledPhases(r)},
                        {"message", r.message}, {"results", results},
                        {"expectations", r.summary.is_null() ? nlohmann::json::array()
                                                             : r.summary.value("expectations", nlohmann::json::array())}});
    }
    return {{"file", file}, {"vary", v}, {"runs", runs}};
}

} // namespace oh
