// Benchmark (not a test): settles ~2800 discs of radius 3-5 mm in the paper's 400 x 450 mm box,
// then times a fixed number of steps of the settled packing. Prints particle-steps/s, contacts
// per particle and peak memory. Run several times and quote the median: this machine is shared.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <sys/resource.h>

#include "packing.h"
#include "world.h"

int main(int argc, char** argv)
{
    using namespace oh;
    const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
    LatticeFillDef fill;
    fill.y_max_m = 1.0;
    fill.count = 2800;
    WorldDef def;
    World w(def, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.4, 1.0, false));
    const auto t_settle = std::chrono::steady_clock::now();
    w.advanceTo(1.5);
    const double settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
    fmt::print("settled {} discs for {:.2f} s simulated ({} steps, dt {:.3g} s) in {:.1f} s wall; "
               "kinetic energy {:.3e} J/m\n",
               w.particles().size(), w.time(), w.stepCount(), w.timeStep(), settle_wall, w.kineticEnergy());
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k) w.step();
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        fmt::print("settled box: {} particles x {} steps in {:.3f} s: {:.3e} particle-steps/s, "
                   "{:.2f} contacts per particle, peak memory {:.1f} MiB\n",
                   w.particles().size(), steps, sec, double(w.particles().size()) * steps / sec,
                   double(w.contacts().touchingCount()) / w.particles().size(), ru.ru_maxrss / 1024.0);
    }
}
