// Until the scenario files land: a built-in demo that settles discs in the paper's box and prints
// the wall forces.
#include <cstdio>
#include <fmt/format.h>

#include "errors.h"
#include "packing.h"
#include "wall_sensors.h"

int main()
{
    using namespace oh;
    try {
        LatticeFillDef fill;
        fill.y_max_m = 0.9;
        fill.count = 1200;
        WorldDef def;
        World w(def, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.4, 0.9, false));
        fmt::print("{} discs, dt = {:.3g} s (critical {:.3g} s)\n", w.particles().size(), w.timeStep(),
                   w.timeStepLimit().critical_s);
        WallSensors sensors(w, WallSensorDef{});
        for (double t = 0.25; t <= 2.0 + 1e-9; t += 0.25) {
            w.advanceTo(t);
            fmt::print("t = {:.2f} s  kinetic energy {:.3e} J/m  contacts {}\n", w.time(),
                       w.kineticEnergy(), w.contacts().touchingCount());
        }
        sensors.reset(w.time());
        for (int k = 0; k < 1000; ++k) {
            w.step();
            sensors.observe(w);
        }
        for (size_t k = 0; k < w.walls().size(); ++k) {
            const WallProfile p = sensors.profile(int(k), w.time());
            fmt::print("wall {:6s}: normal {:8.2f} N/m  shear {:8.2f} N/m\n", w.walls()[k].name,
                       p.normal_force_n, p.shear_force_n);
        }
        fmt::print("weight {:.2f} N/m\n", w.totalMass() * 9.81);
    } catch (const InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const SimulationError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 3;
    }
}
