#pragma once
// A scenario as a LAMMPS 2021 input deck (in.orehold) and data file (data.orehold): the particles
// as given (the fill's lattice, or a run's final state), the box's walls as fix wall/gran planes,
// gravity, the contact law as pair_style granular sub-models (lammps_mapping.h), the time step, and
// outputs for per-wall forces, contact points and the kinetic energy. What LAMMPS cannot express is
// refused (InputError) or listed in `notes`, each with what the deck does instead.
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "world.h"

namespace oh {

struct LammpsExportOptions {
    /// The paper's rotation cap (and constant_torque) have no LAMMPS model: "" refuses them,
    /// "none" drops rolling resistance, "sds" maps it to `rolling sds` (README.md).
    std::string rolling_as;
    double first_run_s = 0;  ///< simulated time of the deck's first run, before the window
    /// --3d-slab: > 0 makes the section a slab of spheres this thick (m), periodic along the ship's
    /// length (z), with Hertz contacts of the same material (README.md); 0: 2D discs.
    double slab_m = 0;
};

struct LammpsDeck {
    std::string input;               ///< in.orehold
    std::string data;                ///< data.orehold
    std::vector<std::string> notes;  ///< features not exported or approximated, one line each
    long long first_run_steps = 0, window_steps = 0, series_every_steps = 0;
};

/// The deck for scenario `sc` whose World `w` holds the particles to export (its time step and
/// resolved contact law are used). Throws InputError for what cannot be exported.
LammpsDeck lammpsDeck(const ScenarioDef& sc, const World& w, const LammpsExportOptions& opt);

} // namespace oh
