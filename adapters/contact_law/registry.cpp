// The one table from sub-model names to their enums, and the validation of a ContactLawDef.
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "contact_law/contact_law.h"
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
                                      {"hooke", NormalModel::hooke}};
const Entry<SlipReset> kSlip[] = {{"spring", SlipReset::spring},
                                  {"spring_dashpot", SlipReset::spring_dashpot}};
const Entry<RollingModel> kRolling[] = {{"none", RollingModel::none},
                                        {"paper_reduced", RollingModel::paper_reduced},
                                        {"paper_literal", RollingModel::paper_literal},
                                        {"constant_torque", RollingModel::constant_torque},
                                        {"epsd", RollingModel::epsd}};
const char* const kDamping[] = {"ratio", "restitution", "none"};
const char* const kTangential[] = {"linear_history", "none"};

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
        throw InputError(fmt::format("contact.{} = {}: out of range (allowed: {})", key, v, range));
}

double frictionCoefficient(const char* key, double deg)
{
    if (!(deg >= 0.0 && deg < 90.0))
        throw InputError(fmt::format("contact.{} = {}: out of range (allowed: [0, 90) deg)", key, deg));
    return std::tan(deg * M_PI / 180.0);
}

} // namespace

const std::vector<std::string>& normalModelNames() { static auto v = namesOf(kNormal); return v; }
const std::vector<std::string>& dampingModelNames() { static auto v = namesOf(kDamping); return v; }
const std::vector<std::string>& tangentialModelNames() { static auto v = namesOf(kTangential); return v; }
const std::vector<std::string>& slipResetNames() { static auto v = namesOf(kSlip); return v; }
const std::vector<std::string>& rollingModelNames() { static auto v = namesOf(kRolling); return v; }

ContactLaw resolveContactLaw(const ContactLawDef& def, const MaterialDef& particle,
                             const WallMaterialDef& wall)
{
    ContactLaw law;
    law.normal = lookup(kNormal, "normal", def.normal);
    if (law.normal == NormalModel::hooke) {
        requireRange("normal_stiffness", def.normal_stiffness_n_m, 1e-300, INFINITY, "> 0 N/m");
        law.k_n_pp = law.k_n_pw = def.normal_stiffness_n_m;
    } else {
        requireRange("youngs_modulus", particle.youngs_modulus_pa, 1e-300, INFINITY, "> 0 Pa");
        requireRange("poisson_ratio", particle.poisson_ratio, -1.0, 0.4999999, "(-1, 0.5)");
        const double e = particle.youngs_modulus_pa, nu = particle.poisson_ratio;
        law.k_n_pp = hertzLineStiffness(effectiveModulus(e, nu, e, nu));
        law.k_n_pw = hertzLineStiffness(
            effectiveModulus(e, nu, wall.youngs_modulus_pa, wall.poisson_ratio));
    }

    if (def.damping == "ratio") {
        requireRange("damping_ratio", def.damping_ratio, 0.0, 1e3, "[0, 1000]");
        law.zeta_n = def.damping_ratio;
    } else if (def.damping == "restitution") {
        requireRange("restitution", def.restitution, 1e-6, 1.0, "[1e-6, 1]");
        law.zeta_n = dampingRatioForRestitution(def.restitution);
    } else if (def.damping == "none") {
        law.zeta_n = 0.0;
    } else {
        unknown("damping", def.damping, dampingModelNames());
    }
    requireRange("tangential_damping_ratio", def.tangential_damping_ratio, 0.0, 1e3, "[0, 1000]");
    law.zeta_t = def.damping == "none" ? 0.0 : def.tangential_damping_ratio;

    if (def.tangential == "none") {
        law.friction = false;
    } else if (def.tangential != "linear_history") {
        unknown("tangential", def.tangential, tangentialModelNames());
    }
    const double nu = particle.poisson_ratio;
    law.kappa = def.stiffness_ratio < 0 ? 2.0 * (1.0 - nu) / (2.0 - nu) : def.stiffness_ratio;
    requireRange("stiffness_ratio", law.kappa, 1e-6, 10.0, "[1e-6, 10] (or < 0 for Mindlin's)");
    law.reset = lookup(kSlip, "slip_reset", def.slip_reset);
    law.mu_pp = frictionCoefficient("friction_particle_deg", def.friction_particle_deg);
    law.mu_pw = frictionCoefficient("friction_wall_deg", def.friction_wall_deg);

    law.rolling = lookup(kRolling, "rolling", def.rolling);
    requireRange("rolling_limit_mgr", def.rolling_limit_mgr, 0.0, 1e3, "[0, 1000] m g r");
    requireRange("rolling_friction", def.rolling_friction, 0.0, 10.0, "[0, 10]");
    requireRange("rolling_damping_ratio", def.rolling_damping_ratio, 0.0, 1e3, "[0, 1000]");
    law.alpha = def.rolling_limit_mgr;
    law.mu_r = def.rolling_friction;
    law.eta_r = def.rolling_damping_ratio;
    return law;
}

} // namespace oh
