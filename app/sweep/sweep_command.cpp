// `orehold sweep`: the plan checked, then run (or emitted, or collected), and the table written.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <thread>

#include "atomic_file.h"
#include "commands.h"
#include "errors.h"
#include "run/progress.h"
#include "scenario/scenario.h"
#include "sweep/sweep_forecast.h"
#include "sweep/sweep_jobs.h"
#include "sweep/sweep_table.h"

namespace oh {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_sweep_stop = 0;

void onSweepSignal(int) { g_sweep_stop = 1; }

double now()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string clockText(double s)
{
    const int t = int(std::max(0.0, s));
    return fmt::format("{}:{:02d}", t / 60, t % 60);
}

void writeTable(const std::string& out, const std::string& file, const std::vector<Vary>& vary,
                const std::vector<RunRecord>& rows)
{
    writeFileAtomically((fs::path(out) / "sweep.csv").string(), sweepCsv(vary, rows));
    writeFileAtomically((fs::path(out) / "sweep.json").string(), sweepJson(file, vary, rows).dump(2) + "\n");
}

/// 0 all ok, 5 some expectation failed, 3 some run failed or is missing, 130 interrupted.
int sweepExitCode(const std::vector<RunRecord>& rows)
{
    int rc = 0;
    for (const RunRecord& r : rows) {
        if (r.status == RunStatus::interrupted) return 130;
        if (r.status == RunStatus::failed || r.status == RunStatus::missing) rc = 3;
        if (r.status == RunStatus::expectation_failed && rc == 0) rc = kExpectationFailedExit;
    }
    return rc;
}

/// Runs the runs at `todo` (indices into rows), `jobs` at a time, updating rows and the table.
void runAll(const SweepArgs& a, const std::string& file, const std::string& out, const std::vector<Vary>& vary,
            std::vector<RunRecord>& rows, const std::vector<size_t>& todo, int jobs, int skipped)
{
    struct sigaction sa = {};
    sa.sa_handler = onSweepSignal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    const std::string exe = selfExecutable();
    const bool tty = isTerminal();
    std::map<pid_t, std::pair<size_t, double>> running;  // pid -> row, start time
    size_t next = 0;
    int done = 0, failed = 0;
    bool forwarded = false, ended = false;  // ended: a run ended since the last line
    const double t0 = now();
    double last_line = -1e9;
    const auto progress = [&](bool force) {
        if (a.quiet || (!force && (!tty || now() - last_line < 1))) return;
        last_line = now();
        const double elapsed = now() - t0;
        const std::string eta = done > 0 ? clockText(elapsed / done * double(todo.size() - size_t(done))) : "?";
        fmt::print(stderr, "{}sweep: {}/{} runs done ({} skipped), {} failed, {} running, {} elapsed, ETA {}{}",
                   tty ? "\r" : "", skipped + done, rows.size(), skipped, failed, running.size(), clockText(elapsed), eta,
                   tty ? "   " : "\n");
        std::fflush(stderr);
    };
    while (next < todo.size() || !running.empty()) {
        if (g_sweep_stop && !forwarded) {
            // Children in the terminal's process group have the signal already; the others get it now.
            for (const auto& [pid, job] : running) kill(pid, SIGINT);
            forwarded = true;
        }
        while (!g_sweep_stop && next < todo.size() && int(running.size()) < jobs) {
            RunRecord& r = rows[todo[next++]];
            const std::string dir = (fs::path(out) / r.run.dir).string();
            fs::create_directories(dir);
            running[spawnSelfLogged(childArgv(exe, file, r.run, dir), (fs::path(dir) / "log.txt").string())] = {
                size_t(&r - rows.data()), now()};
        }
        if (ended && !tty) progress(true);  // after the next runs started, so that "running" is right
        ended = false;
        if (g_sweep_stop && running.empty()) break;
        pid_t pid = 0;
        int code = 0;
        if (!reapFinished(pid, code)) {
            progress(false);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            continue;
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        RunRecord& r = rows[it->second.first];
        const double wall = now() - it->second.second;
        running.erase(it);
        r = readRunFolder(r.run, (fs::path(out) / r.run.dir).string());
        r.exit_code = code;
        if (code == 130) r.status = RunStatus::interrupted;
        else if (r.summary.is_null() || (code != 0 && code != kExpectationFailedExit)) r.status = RunStatus::failed;
        if (std::isnan(r.wall_s)) r.wall_s = wall;
        done += 1;
        failed += r.status == RunStatus::failed;
        writeTable(out, file, vary, rows);
        ended = true;
    }
    if (tty || done == 0 || ended) progress(true);  // without a terminal each ended run printed its line
    if (tty && !a.quiet) fmt::print(stderr, "\n");
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

} // namespace

int sweepCommand(const SweepArgs& a)
{
    const std::string file = fs::absolute(a.file).lexically_normal().string();
    std::vector<Vary> vary;
    for (const std::string& v : a.vary) vary.push_back(parseVary(v));
    std::vector<long long> seeds;
    for (long long s = 1; s <= a.seeds; ++s) seeds.push_back(s);
    std::vector<PlannedRun> plan = expandPlan(vary, seeds.empty() ? std::vector<long long>{0} : seeds);
    validatePlan(file, plan);
    if (seeds.empty()) {  // the file's own seed (the file may be valid only with the varied values)
        std::vector<std::string> sets = runSets(plan[0]);
        sets.pop_back();  // the placeholder seed
        plan = expandPlan(vary, {static_cast<long long>(loadScenario(file, sets).seed)});
    }
    const std::string out = fs::absolute(a.out_dir.empty() ? fs::path("runs") / (fs::path(a.file).stem().string() + "_sweep")
                                                           : fs::path(a.out_dir)).lexically_normal().string();
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError(fmt::format("--out {}: cannot create the sweep folder ({})", out, ec.message()));

    std::vector<RunRecord> rows;
    std::vector<size_t> todo;
    for (const PlannedRun& r : plan) {
        rows.push_back(readRunFolder(r, (fs::path(out) / r.dir).string()));
        if (rows.back().summary.is_null()) todo.push_back(rows.size() - 1);
    }
    if (!a.emit.empty()) {
        std::string lines;
        const std::string exe = selfExecutable();
        for (size_t k : todo) {
            const std::string dir = (fs::path(out) / rows[k].run.dir).string();
            lines += shellLine(childArgv(exe, file, rows[k].run, dir), dir) + "\n";
        }
        writeFileAtomically(a.emit, lines);
        fmt::print("{}: {} commands ({} of {} runs finished already); afterwards: orehold sweep ... --collect\n",
                   a.emit, todo.size(), rows.size() - todo.size(), rows.size());
        return 0;
    }
    const double t0 = now();
    if (!a.collect) {
        const int cores = std::max(1, int(std::thread::hardware_concurrency()));
        const int jobs = a.jobs > 0 ? a.jobs : cores;
        if (!a.quiet) {  // the forecast's calibrations only where it is printed
            std::vector<PlannedRun> to_run;
            for (size_t k : todo) to_run.push_back(rows[k].run);
            const SweepForecast f = forecastSweep(file, to_run, jobs, cores);
            const std::string left_out = f.not_forecast > 0 ? fmt::format("; {} not forecast: their check fails", f.not_forecast) : "";
            fmt::print(stderr, "sweep: {} runs in {}, {} finished already, {} to run, {} at once; forecast {} (longest {}){}\n",
                       rows.size(), out, rows.size() - todo.size(), todo.size(), jobs, clockText(f.wall_s), clockText(f.longest_s),
                       left_out);
        }
        runAll(a, file, out, vary, rows, todo, jobs, int(rows.size() - todo.size()));
    }
    writeTable(out, file, vary, rows);
    const int rc = sweepExitCode(rows);
    if (!a.quiet)
        fmt::print("sweep ({} elapsed): {}; the table: {}/sweep.csv and sweep.json\n", clockText(now() - t0),
                   rc == 0 ? "all runs ok" : rc == 130 ? "interrupted; run the same command again to continue"
                           : rc == kExpectationFailedExit ? "some runs missed an expectation" : "some runs failed or are missing",
                   out);
    return rc;
}

} // namespace oh
