#include "scenario/materials_report.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace oh {
namespace {

nlohmann::json optional(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

struct PairRow {
    std::string kind;  ///< particle | wall
    int a, b;          ///< particle material, other particle's or the wall's
    const PairLaw* law;
};

/// The particle materials in use, and the walls'.
std::vector<PairRow> pairsInUse(const ScenarioDef& s, const ContactLaw& law)
{
    std::vector<int> particles, walls;
    const auto add = [](std::vector<int>& v, int m) {
        if (std::find(v.begin(), v.end(), m) == v.end()) v.push_back(m);
    };
    if (s.families.empty()) add(particles, kDefaultParticleMaterial);
    for (const FamilyDef& f : s.families) add(particles, f.material);
    for (const WallDef& w : containerWalls(s)) add(walls, w.material);
    const PairTable& t = law.pairs;
    std::vector<PairRow> out;
    for (size_t i = 0; i < particles.size(); ++i)
        for (size_t j = i; j < particles.size(); ++j)
            out.push_back({"particle", particles[i], particles[j], &t.pp[size_t(t.particlePair(particles[i], particles[j]))]});
    for (int a : particles)
        for (int w : walls) out.push_back({"wall", a, w, &t.pw[size_t(t.wallPair(a, w))]});
    return out;
}

double degrees(double mu) { return std::atan(mu) * 180.0 / M_PI; }

} // namespace

nlohmann::json materialsJson(const ScenarioDef& s)
{
    using nlohmann::json;
    const std::vector<NamedMaterial> all = scenarioMaterials(s);
    json materials = json::array();
    for (const NamedMaterial& m : all)
        materials.push_back({{"name", m.name}, {"density_kg_m3", m.def.density_kg_m3},
                             {"youngs_modulus_pa", std::isfinite(m.def.youngs_modulus_pa) ? json(m.def.youngs_modulus_pa) : json("rigid")},
                             {"poisson_ratio", m.def.poisson_ratio}, {"friction_deg", optional(m.friction_deg)},
                             {"rolling_friction", optional(m.rolling_friction)}, {"restitution", optional(m.restitution)}});
    json pairs = json::array();
    for (const MaterialPairDef& p : s.world.material_pairs)
        pairs.push_back({{"materials", {all[size_t(p.a)].name, all[size_t(p.b)].name}}, {"friction_deg", optional(p.friction_deg)},
                         {"rolling_friction", optional(p.rolling_friction)}, {"restitution", optional(p.restitution)}});
    json walls = json::object();
    for (const WallDef& w : containerWalls(s)) walls[w.name] = all[w.material].name;
    json families = json::array();
    for (const FamilyDef& f : s.families)
        families.push_back({{"material", all[f.material].name}, {"fraction", f.fraction}, {"radius_min_m", f.sizes.r_min_m},
                            {"radius_max_m", f.sizes.r_max_m}, {"classes", f.sizes.classes}, {"radii_m", f.sizes.radii_m},
                            {"fractions", f.sizes.fractions}});
    return {{"materials", materials}, {"material_pairs", pairs}, {"wall_materials", walls}, {"families", families}};
}

nlohmann::json pairTableJson(const ScenarioDef& s, const ContactLaw& law)
{
    const std::vector<NamedMaterial> all = scenarioMaterials(s);
    nlohmann::json out = nlohmann::json::array();
    for (const PairRow& r : pairsInUse(s, law))
        out.push_back({{"kind", r.kind}, {"materials", {all[size_t(r.a)].name, all[size_t(r.b)].name}}, {"k_n_n_m", r.law->k_n},
                       {"stiffness_ratio", r.law->kappa}, {"friction", r.law->mu}, {"friction_deg", degrees(r.law->mu)},
                       {"damping_ratio_normal", r.law->zeta_n}, {"rolling_friction", r.law->mu_r}});
    return out;
}

std::string pairTableText(const ScenarioDef& s, const ContactLaw& law)
{
    if (s.world.materials.empty()) return "";
    const std::vector<NamedMaterial> all = scenarioMaterials(s);
    std::string out = "  materials:\n";
    for (const NamedMaterial& m : all)
        out += fmt::format("    {:<16} density {:.6g} kg/m3, E {:.6g} Pa, nu {:.6g}\n", m.name, m.def.density_kg_m3,
                           m.def.youngs_modulus_pa, m.def.poisson_ratio);
    out += "  pairs (kind, materials: K_n N/m, K_t/K_n, friction deg, zeta_n, mu_r):\n";
    for (const PairRow& r : pairsInUse(s, law))
        out += fmt::format("    {:<8} {} - {}: {:.6g}, {:.6g}, {:.6g}, {:.6g}, {:.6g}\n", r.kind, all[size_t(r.a)].name,
                           all[size_t(r.b)].name, r.law->k_n, r.law->kappa, degrees(r.law->mu), r.law->zeta_n, r.law->mu_r);
    return out;
}

} // namespace oh
