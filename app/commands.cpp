#include "commands.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/derived.h"
#include "run/limits.h"
#include "run/runner.h"
#include "scenario/materials_report.h"
#include "scenario/scenario.h"
#include "serve/file_server.h"

namespace oh {
namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop.store(true); }

void installSignalHandlers()
{
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

} // namespace

int runCommand(const RunArgs& a)
{
    std::vector<std::string> sets = a.sets;
    if (a.seed >= 0) sets.push_back(fmt::format("seed={}", a.seed));
    std::string resolved;
    // Validates, with messages naming the user's file; the limits are checked before anything is written.
    const Preflight pre = preflight(loadScenario(a.file, sets, &resolved), a.max_time_s);
    RunOptions opt;
    opt.forecast = {pre.forecast.wall_s, pre.forecast.wall_longest_s};
    opt.out_dir = a.out_dir.empty() ? (std::filesystem::path("runs") / std::filesystem::path(a.file).stem()).string() : a.out_dir;
    opt.stop = &g_stop;
    if (a.stop_at_s >= 0) opt.stop_at_s = a.stop_at_s;
    opt.quiet = a.quiet;
    opt.threads = a.threads;
    // The run reads the scenario as `resume` will: base files merged, overrides applied, from the
    // run folder, so that both see exactly the same numbers.
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    if (ec) throw InputError(fmt::format("--out {}: cannot create the run folder ({})", opt.out_dir, ec.message()));
    const std::string copy = (std::filesystem::path(opt.out_dir) / "scenario.toml").string();
    writeFileAtomically(copy, "# " + a.file + " as run (base files merged, --set applied)\n" + resolved);
    Runner runner(loadScenario(copy, {}), opt);
    std::unique_ptr<FileServer> server;
    if (a.serve_port >= 0) {
        server = std::make_unique<FileServer>(opt.out_dir, a.serve_port);
        fmt::print(stderr, "serving {} at http://127.0.0.1:{}/ while the run goes on\n", opt.out_dir, server->port());
    }
    installSignalHandlers();
    return runner.run();
}

int resumeCommand(const std::string& dir, bool quiet, int threads)
{
    const std::string file = (std::filesystem::path(dir) / "scenario.toml").string();
    // A run killed between making its folder and copying its scenario there left the folder only.
    if (!std::filesystem::exists(file))
        throw InputError(fmt::format("{}: no checkpoint to resume from (no scenario.toml: the run stopped before it began)", dir));
    RunOptions opt;
    opt.out_dir = dir;
    opt.stop = &g_stop;
    opt.quiet = quiet;
    opt.threads = threads;
    Runner runner = Runner::resume(loadScenario(file, {}), opt);
    installSignalHandlers();
    return runner.run();
}

int checkCommand(const std::string& file, const std::vector<std::string>& sets, double max_time_s)
{
    const ScenarioDef sc = loadScenario(file, sets);
    const nlohmann::json pre = preflightJson(preflight(sc, max_time_s));
    const Particles all = sc.fill.method == FillMethod::pour ? pourSizeSample(sc) : scenarioParticles(sc);
    const World w(sc.world, sc.fill.method == FillMethod::layers ? layerOf(all, 0, std::min<int>(sc.fill.layers, int(all.size()))) : all,
                  containerWalls(sc));
    const nlohmann::json d = derivedJson(sc, w);
    fmt::print("{}: ok\n", file);
    fmt::print("  {}\n", sc.title);
    for (const auto& [k, v] : d.items())
        if (k != "material_pairs") fmt::print("  {:<32} {}\n", k, v.dump());  // a table, below
    for (const auto& [k, v] : pre.items())
        if (k != "phases") fmt::print("  {:<32} {}\n", k, v.dump());
    for (const nlohmann::json& p : pre["phases"])
        fmt::print("    {:<22} {:>10.4g} s simulated, {:>10.0f} particles\n", p["phase"].get<std::string>(),
                   p["simulated_s"].get<double>(), p["particles"].get<double>());
    // The plates' angles are the rule's, on the side of the fill lattice's centre.
    Vec2 centre = Vec2::Zero();
    for (const Vec2& x : all.pos) centre += x / double(all.size());
    fmt::print("{}", plateTable(containerWalls(sc), centre));
    fmt::print("{}", pairTableText(sc, w.law()));
    for (const ExpectDef& e : sc.expect) fmt::print("  expect {} in [{:.6g}, {:.6g}]\n", e.key, e.min, e.max);
    return 0;
}

} // namespace oh
