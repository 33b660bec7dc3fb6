#pragma once
// `orehold export-lammps FILE --out DIR`: writes in.orehold and data.orehold (lammps_deck.h), the
// scenario as exported (scenario.toml, for import-lammps), and prints what was not exported.
// Exit code 0, or InputError (2) for what cannot be exported.
#include <string>
#include <vector>

namespace oh {

struct ExportLammpsArgs {
    std::string file;
    std::vector<std::string> sets;
    std::string out_dir;
    std::string particles_csv;  ///< a run's particles.csv to start from instead of the fill lattice
    std::string rolling_as;     ///< "", "none", "sds"
    double slab_m = 0;          ///< --3d-slab THICKNESS (m); 0: 2D
    double first_run_s = -1;    ///< < 0: settle_max + run_after from the lattice, run_after from a run's state
};

int exportLammpsCommand(const ExportLammpsArgs& args);

} // namespace oh
