#include "commands.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/derived.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace oh {
namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop.store(true); }

void installSignalHandlers()
{
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot read", path));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

int runCommand(const RunArgs& a)
{
    std::vector<std::string> sets = a.sets;
    if (a.seed >= 0) sets.push_back(fmt::format("seed={}", a.seed));
    ScenarioDef sc = loadScenario(a.file, sets);
    RunOptions opt;
    opt.out_dir = a.out_dir.empty() ? (std::filesystem::path("runs") / std::filesystem::path(a.file).stem()).string() : a.out_dir;
    opt.stop = &g_stop;
    if (a.stop_at_s >= 0) opt.stop_at_s = a.stop_at_s;
    opt.quiet = a.quiet;
    Runner runner(std::move(sc), opt);
    // What `resume` needs to rebuild the same scenario: the file as it was, and the overrides.
    writeFileAtomically((std::filesystem::path(opt.out_dir) / "scenario.toml").string(), readText(a.file));
    writeFileAtomically((std::filesystem::path(opt.out_dir) / "overrides.json").string(),
                        nlohmann::json(sets).dump() + "\n");
    installSignalHandlers();
    return runner.run();
}

int resumeCommand(const std::string& dir, bool quiet)
{
    const std::string file = (std::filesystem::path(dir) / "scenario.toml").string();
    const std::string overrides = (std::filesystem::path(dir) / "overrides.json").string();
    std::vector<std::string> sets;
    try {
        sets = nlohmann::json::parse(readText(overrides)).get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: unreadable ({})", overrides, e.what()));
    }
    RunOptions opt;
    opt.out_dir = dir;
    opt.stop = &g_stop;
    opt.quiet = quiet;
    Runner runner = Runner::resume(loadScenario(file, sets), opt);
    installSignalHandlers();
    return runner.run();
}

int checkCommand(const std::string& file, const std::vector<std::string>& sets)
{
    const ScenarioDef sc = loadScenario(file, sets);
    const Particles all = scenarioParticles(sc);
    const World w(sc.world, sc.fill.method == "layers" ? layerOf(all, 0, std::min<int>(sc.fill.layers, int(all.size()))) : all,
                  containerWalls(sc));
    const nlohmann::json d = derivedJson(sc, w);
    fmt::print("{}: ok\n", file);
    fmt::print("  {}\n", sc.title);
    for (const auto& [k, v] : d.items()) fmt::print("  {:<32} {}\n", k, v.dump());
    return 0;
}

} // namespace oh
