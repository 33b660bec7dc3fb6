// The one table from sub-model names to their enums, and the validation of a ContactLawDef.
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "contact_law/contact_law.h"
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

ContactLaw resolveContactLaw(const ContactLawDef& def, const MaterialDef& particle,
                             const WallMaterialDef& wall)
{
    validate(def);
    ContactLaw law;
    law.normal = lookup(kNormal, "normal", def.normal);
    if (law.normal == NormalModel::hooke) {
        if (!def.normal_stiffness_n_m)
            throw InputError("contact.normal_stiffness: required with normal = \"hooke\" (allowed: > 0 Pa, i.e. N/m per metre)");
        law.k_n_pp = law.k_n_pw = *def.normal_stiffness_n_m;
    } else {
        requireRange("material.youngs_modulus", particle.youngs_modulus_pa, 1e-300, INFINITY, "> 0 Pa");
        requireRange("material.poisson_ratio", particle.poisson_ratio, -1.0, 0.4999999, "(-1, 0.5)");
        const double e = particle.youngs_modulus_pa, nu = particle.poisson_ratio;
        law.e_star_pp = effectiveModulus(e, nu, e, nu);
        law.e_star_pw = effectiveModulus(e, nu, wall.youngs_modulus_pa, wall.poisson_ratio);
        if (law.normal == NormalModel::hertz) {
            law.g_star_pp = effectiveShearModulus(e, nu, e, nu);
            law.g_star_pw = effectiveShearModulus(e, nu, wall.youngs_modulus_pa, wall.poisson_ratio);
            law.impact_velocity_m_s = def.impact_velocity_m_s;
        } else {
            law.k_n_pp = hertzLineStiffness(law.e_star_pp);
            law.k_n_pw = hertzLineStiffness(law.e_star_pw);
        }
    }
    requireHertzPartners(def, law.normal == NormalModel::hertz);

    const bool hertz = law.normal == NormalModel::hertz;
    if (def.damping == "ratio") law.zeta_n = def.damping_ratio;
    else if (def.damping == "restitution") law.zeta_n = hertz ? hertzDampingRatio(def.restitution) : dampingRatioForRestitution(def.restitution);
    else if (def.damping == "none") law.zeta_n = 0.0;
    else unknown("damping", def.damping, dampingModelNames());
    law.zeta_t = def.damping == "none" ? 0.0 : def.tangential_damping_ratio;
    // Hertz from a restitution: the tangential dashpot is the normal one's analogue (LIGGGHTS).
    if (hertz && def.damping == "restitution") law.zeta_t = law.zeta_n;

    if (def.tangential == "none") law.friction = false;
    else if (def.tangential != "linear_history" && def.tangential != "mindlin") unknown("tangential", def.tangential, tangentialModelNames());
    const double nu = particle.poisson_ratio;
    if (!hertz) law.kappa = def.stiffness_ratio ? *def.stiffness_ratio : 2.0 * (1.0 - nu) / (2.0 - nu);
    law.reset = lookup(kSlip, "slip_reset", def.slip_reset);
    law.mu_pp = frictionCoefficient(def.friction_particle_deg);
    law.mu_pw = frictionCoefficient(def.friction_wall_deg);

    law.rolling = lookup(kRolling, "rolling", def.rolling);
    law.alpha = def.rolling_limit_mgr;
    law.mu_r = def.rolling_friction;
    law.eta_r = def.rolling_damping_ratio;
    law.f_r = def.rolling_limit_damping;
    return law;
}

} // namespace oh
