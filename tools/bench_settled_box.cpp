// Benchmark (not a test): settles ~2800 discs of radius 3-5 mm in the paper's 400 x 450 mm box,
// then times a fixed number of steps of the settled packing. Prints particle-steps/s, contacts
// per particle and peak memory. Run several times and quote the median: this machine is shared.
//   orehold_bench [steps] [repeats] [disc|pentagon|hexagon|octagon|irregular] [settle_s] [threads] [energy]
// settle_s (default 1.5 s discs, 2.5 s polygons) shortens the settling for quick comparisons;
// threads (default 1; 0: all cores) is WorldDef::threads; energy 1 keeps the energy balance
// (WorldDef::energy_balance, off by default, as in the figures of README.md's Speed).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <sys/resource.h>
#include <time.h>

#include <string>

#include "packing.h"
#include "random.h"
#include "world.h"

// CPU time of the process: on a loaded machine the wall-clock rate measures the other jobs too.
static double cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

int main(int argc, char** argv)
{
    using namespace oh;
    const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    const std::string shape = argc > 3 ? argv[3] : "disc";
    const double settle_s = argc > 4 ? std::atof(argv[4]) : shape == "disc" ? 1.5 : 2.5;
    const int threads = argc > 5 ? std::atoi(argv[5]) : 1;
    const bool energy = argc > 6 && std::atoi(argv[6]) != 0;
    // Polygons reach beyond their equivalent disc: lay the lattice out for discs this much bigger.
    const double bound = shape == "disc" ? 1.0 : 1.45;
    SizeDistributionDef sizes;
    sizes.r_min_m *= bound, sizes.r_max_m *= bound;
    LatticeFillDef fill;
    fill.y_max_m = 2.0;
    fill.count = 2800;
    const Particles sites = latticeFill(fill, sizes);
    Particles particles;
    Rng rng(3);
    for (size_t i = 0; i < sites.size(); ++i) {
        const double r = sites.radius[i] / bound, turn = 2 * M_PI * rng.uniform();
        if (shape == "disc") particles.addDisc(sites.pos[i], r, fill.density_kg_m3);
        else if (shape == "irregular") particles.addPolygon(sites.pos[i], irregularPolygon(rng, 6, r, 1.3, 0.2), fill.density_kg_m3);
        else particles.addPolygon(sites.pos[i], regularPolygon(shape == "pentagon" ? 5 : shape == "hexagon" ? 6 : 8, r, turn), fill.density_kg_m3);
    }
    WorldDef def;
    if (shape != "disc") def.contact.rolling = "none";
    def.threads = threads;
    def.energy_balance = energy;
    World w(def, particles, boxWalls(0.4, 2.0, false));
    const auto t_settle = std::chrono::steady_clock::now();
    w.advanceTo(settle_s);
    const double settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
    fmt::print("settled {} discs for {:.2f} s simulated ({} steps, dt {:.3g} s) in {:.1f} s wall; "
               "kinetic energy {:.3e} J/m\n",
               w.particles().size(), w.time(), w.stepCount(), w.timeStep(), settle_wall, w.kineticEnergy());
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = cpuSeconds();
        for (int k = 0; k < steps; ++k) w.step();
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double cpu = cpuSeconds() - cpu0;
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        fmt::print("settled box ({}): {} particles x {} steps in {:.3f} s: {:.3e} particle-steps/s, "
                   "{:.2e} per CPU second, {:.2f} contacts per particle, peak memory {:.1f} MiB\n",
                   shape, w.particles().size(), steps, sec, double(w.particles().size()) * steps / sec,
                   double(w.particles().size()) * steps / cpu,
                   double(w.contacts().touchingCount()) / w.particles().size(), ru.ru_maxrss / 1024.0);
    }
}
