// Benchmark (not a test): times a fixed number of steps of a settled packing (bench_case.h) and
// prints particle-steps/s per wall-clock and per CPU second (median, min, max of the repeats),
// contacts per particle and peak memory per particle (README.md, "Speed"; tools/bench runs the
// cases and writes report/bench.md). Several --threads run side by side on copies of the same
// settled state, alternating repeats, and must end bit for bit equal.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <time.h>
#include <vector>

#include "bench_case.h"
#include "errors.h"
#include "output/atomic_file.h"
#include "run/process_status.h"
#include "output/csv_writer.h"

namespace {

// CPU time of the process, all threads: on a loaded machine the wall-clock rate measures the
// other jobs too.
double cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Spread {
    double median, min, max;
};

Spread spread(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return {n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.front(), v.back()};
}

// The state a thread count must reproduce bit for bit.
bool sameState(const oh::Particles& a, const oh::Particles& b)
{
    return a.pos == b.pos && a.vel == b.vel && a.angle == b.angle && a.omega == b.omega;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace oh;
    const double rss_at_start = processStatusBytes("VmRSS:");
    BenchCase c;
    std::string case_name = "box", write_particles;
    int steps = 20000, repeats = 3;
    std::vector<int> threads{1};
    double settle_s = -1;
    bool markdown = false, wait = false;
    CLI::App app{"orehold_bench: particle-steps/s of a settled packing (README.md, Speed)"};
    app.add_option("--case", case_name, "box: the 400 mm box; wide: --copies settled boxes side by side")
        ->check(CLI::IsMember({"box", "wide"}));
    app.add_option("--particles", c.particles, "particles in the 400 mm box")->check(CLI::Range(1, 100000));
    app.add_option("--copies", c.copies, "wide: boxes side by side")->check(CLI::Range(1, 10000));
    app.add_option("--shape", c.shape)->check(CLI::IsMember({"disc", "pentagon", "hexagon", "octagon", "irregular"}));
    app.add_option("--law", c.law, "paper: the full law (the paper's cap for discs); lammps: rolling none, "
                                   "slip reset of spring + dashpot, as the LAMMPS deck; paper_reduced: the reduced "
                                   "cap and the spring reset, the defaults of d1f4a54 (to compare with that build)")
        ->check(CLI::IsMember({"paper", "lammps", "paper_reduced"}));
    app.add_option("--threads", threads, "thread counts, e.g. 1,2 (0: all cores); run side by side")
        ->delimiter(',')->check(CLI::Range(0, 256));
    app.add_option("--steps", steps, "timed steps per repeat")->check(CLI::Range(1, 100000000));
    app.add_option("--repeats", repeats)->check(CLI::Range(1, 1000));
    app.add_option("--settle", settle_s, "simulated settling of the box, s (default 1.5 discs, 2.5 polygons)")
        ->check(CLI::Range(0.0, 100.0));
    app.add_option("--energy", c.energy, "1: keep the energy balance (WorldDef::energy_balance)");
    app.add_option("--reorder-every", c.reorder_every, "renumber the particles along a Z-order curve every N steps "
                                                        "(WorldDef::reorder_every; 0 never; discs only)")
        ->check(CLI::Range(0, 1000000000));
    app.add_flag("--markdown", markdown, "also print the summary as report/bench.md's table rows");
    app.add_option("--write-particles", write_particles, "write the timed state as particles.csv (for export-lammps)");
    app.add_flag("--wait", wait, "before each repeat, wait for a line on stdin (tools/bench runs LAMMPS in between)");
    try {
        app.parse(argc, argv);
        if (case_name == "box" && c.copies != 1) throw CLI::ValidationError("--copies", "only with --case wide (allowed: 1 with box)");
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        fmt::print(stderr, "orehold_bench: {}\n", e.what());
        return exit_bad_input;
    }
    c.settle_s = settle_s >= 0 ? settle_s : c.shape == "disc" ? 1.5 : 2.5;
    try {
        auto world = std::make_unique<World>(benchWorldDef(c, threads[0]), benchLattice(c), benchWalls(1));
        const auto t_settle = std::chrono::steady_clock::now();
        world->advanceTo(c.settle_s);
        fmt::print("settled {} {}s ({} law) for {:.3f} s simulated ({} steps, dt {:.17g} s) in {:.1f} s wall; "
                   "kinetic energy {:.3e} J/m\n",
                   world->particles().size(), c.shape, c.law, world->time(), world->stepCount(), world->timeStep(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count(),
                   world->kineticEnergy());
        if (c.copies > 1) { // a fresh World in the settled state of its tiles, springs included
            TiledBoxes tiled = tiledBoxes(world->particles(), world->contacts(), c.copies);
            Particles box_particles = world->particles();
            const size_t box_touching = world->contacts().touchingCount();
            const double time_s = world->time();
            const int64_t steps_done = world->stepCount();
            world.reset();
            // Built on the box's particles (the same time step), then given the tiles: moved in,
            // not copied, so the bench holds one copy of the particles, as a run does.
            world = std::make_unique<World>(benchWorldDef(c, threads[0]), std::move(box_particles), benchWalls(c.copies));
            world->restore(time_s, steps_done, std::move(tiled.particles), tiled.springs.particle, tiled.springs.wall);
            fmt::print("tiles: {} x {} touching contacts carried over with their springs; set-up peak RSS {:.1f} MiB\n",
                       c.copies, box_touching, processStatusBytes("VmHWM:") / 1048576);
        }
        // The tiling's scratch (the tiled copy and its springs, freed above) is not the stepping
        // world's memory: the peak counts from here (proc(5), clear_refs: 5 resets VmHWM).
        if (c.copies > 1) std::ofstream("/proc/self/clear_refs") << "5";
        world->step(); // contact lists and tree built: the memory of the stepping world
        if (c.copies > 1) fmt::print("wide bed: {} touching contacts after its first step\n", world->contacts().touchingCount());
        const double n = double(world->particles().size());
        const double peak = processStatusBytes("VmHWM:");
        const ContactList& pairs = world->contacts();
        fmt::print("pair lists: {:.3f} particle pairs per particle of {} bytes and {:.3f} wall pairs of {}; room for {:.3f} and {:.3f}\n",
                   double(pairs.particle.size()) / n, sizeof(Contact), double(pairs.wall.size()) / n, sizeof(WallContact),
                   double(pairs.particle.capacity()) / n, double(pairs.wall.capacity()) / n);
        if (!write_particles.empty()) writeFileAtomically(write_particles, particleStateCsv(*world));
        // The other thread counts start from this state, springs included.
        std::vector<std::unique_ptr<World>> worlds;
        worlds.push_back(std::move(world));
        for (size_t k = 1; k < threads.size(); ++k) {
            const World& w0 = *worlds[0];
            worlds.push_back(std::make_unique<World>(benchWorldDef(c, threads[k]), w0.particles(), w0.walls()));
            worlds.back()->restore(w0.time(), w0.stepCount(), w0.particles(), w0.contacts().particle, w0.contacts().wall);
        }
        std::vector<std::vector<double>> per_wall(threads.size()), per_cpu(threads.size());
        for (int r = 0; r < repeats; ++r) {
            if (wait) {
                fmt::print("waiting for repeat {}\n", r + 1);
                std::fflush(stdout);
                std::string line;
                std::getline(std::cin, line);
            }
            for (size_t k = 0; k < worlds.size(); ++k) {
                // The last repeat's team spins before it sleeps (libgomp: GOMP_SPINCOUNT, some ms):
                // that CPU time is not this repeat's. Short repeats of one thread read up to 1.7x
                // their CPU time without this wait.
                if (worlds.size() > 1) std::this_thread::sleep_for(std::chrono::milliseconds(50));
                const auto t0 = std::chrono::steady_clock::now();
                const double cpu0 = cpuSeconds();
                for (int s = 0; s < steps; ++s) worlds[k]->step();
                const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const double cpu = cpuSeconds() - cpu0;
                per_wall[k].push_back(n * steps / sec);
                per_cpu[k].push_back(n * steps / cpu);
                fmt::print("repeat {}, threads {}: {} particles x {} steps in {:.6f} s wall, {:.6f} s CPU: "
                           "{:.4e} particle-steps/s, {:.4e} per CPU second\n",
                           r + 1, threads[k], n, steps, sec, cpu, per_wall[k].back(), per_cpu[k].back());
                std::fflush(stdout);
            }
        }
        for (size_t k = 1; k < worlds.size(); ++k)
            if (!sameState(worlds[k]->particles(), worlds[0]->particles()))
                throw SimulationError(fmt::format("threads {} ended in another state than threads {}", threads[k], threads[0]));
        std::string rows;
        for (size_t k = 0; k < worlds.size(); ++k) {
            const Spread w = spread(per_wall[k]), u = spread(per_cpu[k]);
            const double contacts = double(worlds[k]->contacts().touchingCount()) / n;
            // The peak is the first thread count's world's: the others, made after it, are not
            // measured (a thread count's own: run it first, or alone).
            const std::string memory =
                k == 0 ? fmt::format("peak RSS {:.1f} MiB ({:.1f} at start): {:.0f} bytes per particle", peak / 1048576,
                                     rss_at_start / 1048576, (peak - rss_at_start) / n)
                       : fmt::format("peak RSS not measured (the process's is threads {}'s)", threads[0]);
            fmt::print("{} {} {}: {} particles, {} threads, {:.3f} contacts per particle; particle-steps/s median {:.4e} "
                       "(min {:.4e}, max {:.4e}), per CPU second median {:.4e} (min {:.4e}, max {:.4e}); {}\n",
                       case_name, c.shape, c.law, n, threads[k], contacts, w.median, w.min, w.max, u.median, u.min,
                       u.max, memory);
            rows += fmt::format("| {} | {} | {} | {} | {} | {:.2f} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {} |\n",
                                case_name, c.shape, c.law, n, threads[k], contacts, w.median, w.min, w.max, u.median,
                                u.min, u.max,
                                k == 0 ? fmt::format("{:.1f} | {:.0f}", peak / 1048576, (peak - rss_at_start) / n) : "- | -");
        }
        if (worlds.size() > 1) fmt::print("all thread counts ended in the same state, bit for bit\n");
        if (markdown) fmt::print("{}", rows);
    } catch (const InputError& e) {
        fmt::print(stderr, "error: {}\n", e.what());
        return exit_bad_input;
    } catch (const SimulationError& e) {
        fmt::print(stderr, "run failed: {}\n", e.what());
        return exit_run_failed;
    } catch (const OutputError& e) {
        fmt::print(stderr, "output failed: {}\n", e.what());
        return exit_output_failed;
    }
    return exit_ok;
}
