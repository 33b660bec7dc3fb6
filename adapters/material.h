#pragma once
// Material of the particles and of the walls, in SI units. Defaults are the paper's where it gives
// them (E = 10 MPa) and the readings of scenarios/paper/README.md where it is silent (density, Poisson's ratio).
#include <limits>

namespace oh {

struct MaterialDef {
    double density_kg_m3 = 3000.0;   ///< particle density (the paper gives none)
    double youngs_modulus_pa = 10e6; ///< the paper's 10 MPa, lowered from real ore for speed
    double poisson_ratio = 0.3;      ///< the paper gives none
};

struct WallMaterialDef {
    double youngs_modulus_pa = std::numeric_limits<double>::infinity(); ///< rigid by default
    double poisson_ratio = 0.3;
};

} // namespace oh
