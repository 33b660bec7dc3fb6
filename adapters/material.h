#pragma once
// Material of the particles and of the walls, in SI units. Defaults are the paper's where it gives
// them (E = 10 MPa) and the readings of scenarios/paper/README.md where it is silent (density, Poisson's ratio).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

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

/// A material by name, for particle families and walls. The interaction inputs are optional:
/// absent, the pair's value comes from the [contact] section (contact_law/mixing.h).
struct NamedMaterial {
    std::string name;
    MaterialDef def;                        ///< density (particles only), E (infinite: rigid), nu
    std::optional<double> friction_deg;     ///< friction angle this material brings to a pair
    std::optional<double> rolling_friction; ///< mu_r (rolling = constant_torque, epsd)
    std::optional<double> restitution;      ///< e (damping = restitution)
};

/// Values given for one pair of materials (by index), overriding the mixing rules.
struct MaterialPairDef {
    int a = 0, b = 0;
    std::optional<double> friction_deg, rolling_friction, restitution;
};

/// Indices of the two materials every world has: [material] for particles and its wall_* keys.
constexpr uint8_t kDefaultParticleMaterial = 0;
constexpr uint8_t kDefaultWallMaterial = 1;
/// Material indices are one byte in the particle state and the pair tables stay small.
constexpr int kMaxMaterials = 64;

/// The default particle and wall materials as entries 0 and 1, then the named ones.
inline std::vector<NamedMaterial> materialList(const MaterialDef& particle, const WallMaterialDef& wall,
                                               const std::vector<NamedMaterial>& named)
{
    std::vector<NamedMaterial> out = {{"default", particle, {}, {}, {}},
                                      {"default_wall", {0.0, wall.youngs_modulus_pa, wall.poisson_ratio}, {}, {}, {}}};
    out.insert(out.end(), named.begin(), named.end());
    return out;
}

} // namespace oh
