// The one table from sub-model names to their enums, and the validation of a ContactLawDef.
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "contact_law/contact_law.h"
#include "contact_law/damping.h"
#include "contact_law/hertz.h"
#include "contact_law/restitution.h"
#include "errors.h"

namespace oh {
namespace {

template <class E>
struct Entry {
    const char* name;
    E value;
};

const Entry<NormalModel> kNormal[] = {{"hertz_line", NormalModel::hertz_line},
                                      {"hooke", NormalModel::hooke},
                                      {"hertz", NormalModel::hertz}};
const Entry<SlipReset> kSlip[] = {{"spring", SlipReset::spring},
                                  {"spring_dashpot", SlipReset::spring_dashpot}};
const Entry<RollingModel> kRolling[] = {{"none", RollingModel::none},
                                        {"paper_reduced", RollingModel::paper_reduced},
                                        {"paper_literal", RollingModel::paper_literal},
                                        {"constant_torque", RollingModel::constant_torque},
                                        {"epsd", RollingModel::epsd}};
const char* const kDamping[] = {"ratio", "restitution", "none"};
const char* const kTangential[] = {"linear_history", "none", "mindlin"};

template <class T, size_t N>
std::vector<std::string> namesOf(const T (&table)[N])
{
    std::vector<std::string> out;
    for (const auto& e : table) {
        if constexpr (std::is_same_v<T, const char*>) out.emplace_back(e);
        else out.emplace_back(e.name);
    }
    return out;
}

[[noreturn]] void unknown(const char* key, const std::string& value,
                          const std::vector<std::string>& allowed)
{
    throw InputError(fmt::format("contact.{}: unknown model '{}' (allowed: {})", key, value,
                                 fmt::join(allowed, ", ")));
}

template <class E, size_t N>
E lookup(const Entry<E> (&table)[N], const char* key, const std::string& value)
{
    for (const auto& e : table)
        if (value == e.name) return e.value;
    unknown(key, value, namesOf(table));
}

void requireRange(const char* key, double v, double lo, double hi, const char* range)
{
    if (!(v >= lo && v <= hi))
        throw InputError(fmt::format("{} = {}: out of range (allowed: {})", key, v, range));
}

} // namespace

const std::vector<std::string>& normalModelNames() { static auto v = namesOf(kNormal); return v; }
const std::vector<std::string>& dampingModelNames() { static auto v = namesOf(kDamping); return v; }
const std::vector<std::string>& tangentialModelNames() { static auto v = namesOf(kTangential); return v; }
const std::vector<std::string>& slipResetNames() { static auto v = namesOf(kSlip); return v; }
const std::vector<std::string>& rollingModelNames() { static auto v = namesOf(kRolling); return v; }

const std::vector<ContactChoice>& contactChoices()
{
    static const std::vector<ContactChoice> rows = {
        {"normal", &ContactLawDef::normal, normalModelNames, "normal spring: hertz_line K_n = (pi/4) E*, hooke K_n given, or hertz (spheres) F_n = (4/3) E* sqrt(R*) d^1.5"},
        {"damping", &ContactLawDef::damping, dampingModelNames, "dashpots: a ratio of critical, from a restitution, or none"},
        {"tangential", &ContactLawDef::tangential, tangentialModelNames, "linear_history (spring, dashpot, Coulomb slider), mindlin (with hertz: k_t = 8 G* sqrt(R* d)), or none"},
        {"slip_reset", &ContactLawDef::slip_reset, slipResetNames, "while sliding: the spring alone, or spring + dashpot, carry mu F_n"},
        {"rolling", &ContactLawDef::rolling, rollingModelNames, "the paper's cap (reduced or literal reading), Ai et al. type A or C, or none"},
    };
    return rows;
}

const std::vector<ContactParameter>& contactParameters()
{
    static const double below90 = std::nextafter(90.0, 0.0);
    static const std::vector<ContactParameter> rows = {
        {"normal_stiffness", "Pa", 1e-6, 1e15, "> 0 (N/m per metre of thickness, i.e. Pa)", "normal = hooke",
         "K_n, particle-particle and particle-wall", nullptr, &ContactLawDef::normal_stiffness_n_m},
        {"damping_ratio", "", 0, 1e3, "[0, 1000]", "damping = ratio", "zeta of critical, normal dashpot (hertz: of the tangent stiffness 2 E* sqrt(R* d))", &ContactLawDef::damping_ratio},
        {"restitution", "", 1e-6, 1, "[1e-6, 1]", "damping = restitution",
         "e of a head-on impact; zeta from the clamped law's e(zeta) (hertz: LIGGGHTS's beta form, both dashpots)", &ContactLawDef::restitution},
        {"tangential_damping_ratio", "", 0, 1e3, "[0, 1000]", "", "zeta_t of critical, tangential dashpot (from the translational m_eff)",
         &ContactLawDef::tangential_damping_ratio},
        {"stiffness_ratio", "", 1e-6, 10, "[1e-6, 10]; absent: Mindlin's 2(1-nu)/(2-nu)", "tangential = linear_history",
         "K_t / K_n", nullptr, &ContactLawDef::stiffness_ratio},
        {"friction_particle", "deg", 0, below90, "[0, 90) deg", "", "particle-particle friction angle", &ContactLawDef::friction_particle_deg},
        {"friction_wall", "deg", 0, below90, "[0, 90) deg", "", "particle-wall friction angle", &ContactLawDef::friction_wall_deg},
        {"rolling_limit", "", 0, 1e3, "[0, 1000] (units of m g r)", "rolling = paper_reduced, paper_literal",
         "alpha in the paper's cap M_lim = alpha m g r", &ContactLawDef::rolling_limit_mgr},
        {"rolling_friction", "", 0, 10, "[0, 10]", "rolling = constant_torque, epsd", "mu_r: the torque cap mu_r R_r F_n",
         &ContactLawDef::rolling_friction},
        {"rolling_damping_ratio", "", 0, 1e3, "[0, 1000]", "rolling = epsd", "eta_r: dashpot C_r = eta_r 2 sqrt(I_r k_r)",
         &ContactLawDef::rolling_damping_ratio},
        {"rolling_limit_damping", "", 0, 1, "[0, 1]", "rolling = epsd",
         "f of Ai et al. eq. 25: the share of the dashpot kept at full mobilisation (0: off, as Lethe)",
         &ContactLawDef::rolling_limit_damping},
        {"impact_velocity", "m/s", 1e-6, 1e4, "1e-6 to 1e4 m/s", "normal = hertz",
         "the largest expected impact speed: the time step takes Hertz's stiffness at its peak overlap",
         &ContactLawDef::impact_velocity_m_s},
    };
    return rows;
}

namespace {

/// Every row's range, with the TOML key and the value in the message.
void validate(const ContactLawDef& def)
{
    for (const ContactParameter& p : contactParameters()) {
        const std::optional<double> v = p.value ? std::optional<double>(def.*p.value) : def.*p.optional;
        if (v && !(*v >= p.lo && *v <= p.hi))
            throw InputError(fmt::format("contact.{} = {}{}{}: out of range (allowed: {})", p.key, *v,
                                         *p.unit ? " " : "", p.unit, p.allowed));
    }
}

double frictionCoefficient(double deg) { return std::tan(deg * M_PI / 180.0); }

/// Hertz goes with Mindlin (or no friction), and Mindlin's k_t needs Hertz's contact radius; the
/// epsd rolling spring is k_n-proportional, which Hertz does not have as a constant.
void requireHertzPartners(const ContactLawDef& def, bool hertz)
{
    if (hertz && def.tangential == "linear_history")
        throw InputError("contact.tangential = \"linear_history\": not with normal = \"hertz\" (allowed: mindlin, none)");
    if (!hertz && def.tangential == "mindlin")
        throw InputError(fmt::format("contact.tangential = \"mindlin\": needs normal = \"hertz\" (normal is \"{}\"; "
                                     "allowed with it: linear_history, none)", def.normal));
    if (hertz && def.rolling == "epsd")
        throw InputError("contact.rolling = \"epsd\": not with normal = \"hertz\" yet (its spring is 2.25 K_n mu_r^2 R_r^2 "
                         "with a constant K_n; allowed: none, paper_reduced, paper_literal, constant_torque)");
}

} // namespace

namespace {

/// Entry `given` of the explicit pairs for materials a and b (either order), or null.
const MaterialPairDef* givenPair(const std::vector<MaterialPairDef>& pairs, int a, int b)
{
    for (const MaterialPairDef& p : pairs)
        if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &p;
    return nullptr;
}

/// One pair's numbers: stiffness from both materials, the rest given for the pair or mixed.
PairLaw mixPair(const ContactLawDef& def, const ContactLaw& law, const NamedMaterial& a, const NamedMaterial& b,
                bool wall, const MaterialPairDef* given)
{
    const MaterialDef &ma = a.def, &mb = b.def;
    const auto pick = [&](std::optional<double> MaterialPairDef::*pair, std::optional<double> NamedMaterial::*mat, double fallback) {
        return given && given->*pair ? *(given->*pair) : smallerOf(a.*mat, b.*mat, fallback);
    };
    const bool hertz = law.normal == NormalModel::hertz;
    PairLaw out;
    out.e_star = effectiveModulus(ma.youngs_modulus_pa, ma.poisson_ratio, mb.youngs_modulus_pa, mb.poisson_ratio);
    if (hertz) out.g_star = effectiveShearModulus(ma.youngs_modulus_pa, ma.poisson_ratio, mb.youngs_modulus_pa, mb.poisson_ratio);
    // hertz: k_n and kappa stay 0, the springs grow with the overlap (hertz.h).
    if (!hertz) {
        out.k_n = law.normal == NormalModel::hooke ? *def.normal_stiffness_n_m : hertzLineStiffness(out.e_star);
        out.kappa = def.stiffness_ratio ? *def.stiffness_ratio
                                        : mindlinRatio(ma.youngs_modulus_pa, ma.poisson_ratio, mb.youngs_modulus_pa, mb.poisson_ratio);
    }
    out.mu = frictionCoefficient(pick(&MaterialPairDef::friction_deg, &NamedMaterial::friction_deg,
                                      wall ? def.friction_wall_deg : def.friction_particle_deg));
    if (def.damping == "ratio") out.zeta_n = def.damping_ratio;
    else if (def.damping == "restitution") {
        const double e = pick(&MaterialPairDef::restitution, &NamedMaterial::restitution, def.restitution);
        out.zeta_n = hertz ? hertzDampingRatio(e) : dampingRatioForRestitution(e);
    }
    // Hertz from a restitution: the tangential dashpot is the normal one's analogue (LIGGGHTS).
    out.zeta_t = hertz && def.damping == "restitution" ? out.zeta_n : law.zeta_t;
    out.mu_r = pick(&MaterialPairDef::rolling_friction, &NamedMaterial::rolling_friction, def.rolling_friction);
    out.c_n_per_root_m = dashpotCoefficient(out.zeta_n, 1.0, hertz ? kHertzTangent * out.e_star : out.k_n);
    out.c_t_per_root_m = dashpotCoefficient(out.zeta_t, 1.0, hertz ? kMindlin * out.g_star : out.kappa * out.k_n);
    return out;
}

} // namespace

ContactLaw resolveContactLaw(const ContactLawDef& def, const MaterialDef& particle,
                             const WallMaterialDef& wall)
{
    return resolveContactLawWithMaterials(def, materialList(particle, wall, {}), {});
}

ContactLaw resolveContactLawWithMaterials(const ContactLawDef& def, const std::vector<NamedMaterial>& materials,
                                          const std::vector<MaterialPairDef>& pairs)
{
    validate(def);
    if (materials.size() < 2 || materials.size() > size_t(kMaxMaterials))
        throw InputError(fmt::format("materials: {} in all (allowed: the two defaults and up to {} named)", materials.size(),
                                     kMaxMaterials - 2));
    ContactLaw law;
    law.normal = lookup(kNormal, "normal", def.normal);
    if (law.normal == NormalModel::hooke) {
        if (!def.normal_stiffness_n_m)
            throw InputError("contact.normal_stiffness: required with normal = \"hooke\" (allowed: > 0 Pa, i.e. N/m per metre)");
    } else {
        for (size_t m = 0; m < materials.size(); ++m) {
            if (m == kDefaultWallMaterial) continue;  // walls may be rigid; particles not
            const std::string key = m == kDefaultParticleMaterial ? "material" : "materials." + materials[m].name;
            requireRange((key + ".youngs_modulus").c_str(), materials[m].def.youngs_modulus_pa, 1e-300, INFINITY, "> 0 Pa");
            requireRange((key + ".poisson_ratio").c_str(), materials[m].def.poisson_ratio, -1.0, 0.4999999, "(-1, 0.5)");
        }
    }
    if (def.damping != "ratio" && def.damping != "restitution" && def.damping != "none")
        unknown("damping", def.damping, dampingModelNames());
    const bool hertz = law.normal == NormalModel::hertz;
    requireHertzPartners(def, hertz);
    law.zeta_t = def.damping == "none" ? 0.0 : def.tangential_damping_ratio;

    if (def.tangential == "none") law.friction = false;
    else if (def.tangential != "linear_history" && def.tangential != "mindlin") unknown("tangential", def.tangential, tangentialModelNames());
    law.reset = lookup(kSlip, "slip_reset", def.slip_reset);
    law.rolling = lookup(kRolling, "rolling", def.rolling);
    law.alpha = def.rolling_limit_mgr;
    law.eta_r = def.rolling_damping_ratio;
    law.f_r = def.rolling_limit_damping;

    const int n = int(materials.size());
    PairTable& t = law.pairs;
    t.n = n;
    t.pp.resize(size_t(n * n));
    t.pw.resize(size_t(n * n));
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const MaterialPairDef* given = givenPair(pairs, a, b);
            t.pp[size_t(t.particlePair(a, b))] = mixPair(def, law, materials[size_t(a)], materials[size_t(b)], false, given);
            t.pw[size_t(t.wallPair(a, b))] = mixPair(def, law, materials[size_t(a)], materials[size_t(b)], true, given);
        }
    const PairLaw& pp = t.pp[size_t(t.particlePair(kDefaultParticleMaterial, kDefaultParticleMaterial))];
    const PairLaw& pw = t.pw[size_t(t.wallPair(kDefaultParticleMaterial, kDefaultWallMaterial))];
    law.k_n_pp = pp.k_n, law.k_n_pw = pw.k_n;
    law.kappa = pp.kappa;
    law.mu_pp = pp.mu, law.mu_pw = pw.mu;
    law.zeta_n = pp.zeta_n, law.zeta_t = pp.zeta_t;
    law.mu_r = pp.mu_r;
    if (hertz) {
        law.e_star_pp = pp.e_star, law.e_star_pw = pw.e_star;
        law.g_star_pp = pp.g_star, law.g_star_pw = pw.g_star;
        law.impact_velocity_m_s = def.impact_velocity_m_s;
    }
    return law;
}

} // namespace oh
