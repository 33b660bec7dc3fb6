#include "time_step.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "contact_law/hertz.h"
#include "errors.h"

namespace oh {
namespace {

double modeLimit(double k, double m_mode, double zeta)
{
    const double w = std::sqrt(k / m_mode);
    return 2.0 / w * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

} // namespace

TimeStepLimit criticalTimeStep(const ContactLaw& law, double m, double r, double iota)
{
    // Springs of the pair (the particle with its twin: m* = m/2, R* = r/2) and of a wall (m, r).
    double kn_pp = law.k_n_pp, kn_pw = law.k_n_pw, kt_pp = law.kappa * kn_pp, kt_pw = law.kappa * kn_pw;
    const bool hertz = law.normal == NormalModel::hertz;
    if (hertz) {
        const double v = law.impact_velocity_m_s;
        const double a_pp = hertzContactRadius(0.5 * r, hertzImpactOverlap(0.5 * m, 0.5 * r, law.e_star_pp, v));
        const double a_pw = hertzContactRadius(r, hertzImpactOverlap(m, r, law.e_star_pw, v));
        kn_pp = kHertzTangent * law.e_star_pp * a_pp, kn_pw = kHertzTangent * law.e_star_pw * a_pw;
        kt_pp = kMindlin * law.g_star_pp * a_pp, kt_pw = kMindlin * law.g_star_pw * a_pw;
    }
    TimeStepLimit lim;
    lim.normal_s = std::min(modeLimit(kn_pp, 0.5 * m, law.zeta_n), modeLimit(kn_pw, m, law.zeta_n));
    lim.tangential_s = INFINITY;
    if (law.friction) {
        const double inv_mt = 1.0 / m + r * r / (iota * m * r * r);
        const double mt_pp = 0.5 / inv_mt, mt_pw = 1.0 / inv_mt;
        lim.tangential_s = std::min(modeLimit(kt_pp, mt_pp, law.zeta_t * std::sqrt(0.5 * m / mt_pp)),
                                    modeLimit(kt_pw, mt_pw, law.zeta_t * std::sqrt(m / mt_pw)));
    }
    const bool normal_governs = lim.normal_s <= lim.tangential_s;
    lim.critical_s = normal_governs ? lim.normal_s : lim.tangential_s;
    lim.governing = normal_governs ? "normal spring-dashpot" : "tangential spring-dashpot";
    if (hertz) lim.governing += fmt::format(" at the peak overlap of a {:g} m/s impact (contact.impact_velocity)", law.impact_velocity_m_s);
    return lim;
}

namespace {

/// The law with the largest K_n, E*, G*, kappa, zeta_n and zeta_t over the pairs that can occur: each lowers a
/// mode's limit, so the step it gives is stable for every pair.
ContactLaw stiffestPairs(const ContactLaw& law, const Particles& p, const std::vector<uint8_t>& wall_materials)
{
    const PairTable& t = law.pairs;
    if (t.n == 0) return law;  // a law made by hand, without the table
    std::vector<uint8_t> present(size_t(t.n), 0);
    for (uint8_t m : p.material) present[m] = 1;
    ContactLaw out = law;
    out.k_n_pp = out.k_n_pw = out.kappa = out.zeta_n = out.zeta_t = 0.0;
    out.e_star_pp = out.e_star_pw = out.g_star_pp = out.g_star_pw = 0.0;
    const auto take = [&](const PairLaw& pl, double& k_n, double& e_star, double& g_star) {
        k_n = std::max(k_n, pl.k_n);
        e_star = std::max(e_star, pl.e_star);
        g_star = std::max(g_star, pl.g_star);
        out.kappa = std::max(out.kappa, pl.kappa);
        out.zeta_n = std::max(out.zeta_n, pl.zeta_n);
        out.zeta_t = std::max(out.zeta_t, pl.zeta_t);
    };
    for (int a = 0; a < t.n; ++a) {
        if (!present[size_t(a)]) continue;
        for (int b = 0; b < t.n; ++b)
            if (present[size_t(b)]) take(t.pp[size_t(t.particlePair(a, b))], out.k_n_pp, out.e_star_pp, out.g_star_pp);
        for (uint8_t w : wall_materials) take(t.pw[size_t(t.wallPair(a, w))], out.k_n_pw, out.e_star_pw, out.g_star_pw);
    }
    return out;
}

} // namespace

TimeStepLimit criticalTimeStep(const ContactLaw& law, const Particles& p, const std::vector<uint8_t>& wall_materials)
{
    const ContactLaw stiffest = stiffestPairs(law, p, wall_materials);
    size_t lightest = 0;
    double iota_min = INFINITY;
    for (size_t i = 0; i < p.size(); ++i) {
        if (p.mass[i] < p.mass[lightest]) lightest = i;
        iota_min = std::min(iota_min, p.inertia[i] / (p.mass[i] * p.radius[i] * p.radius[i]));
    }
    return criticalTimeStep(stiffest, p.mass[lightest], p.radius[lightest], iota_min);
}

double chooseTimeStep(double requested_s, double safety, const TimeStepLimit& limit)
{
    if (!(safety > 0.0 && safety <= 1.0))
        throw InputError(fmt::format("time_step.safety = {}: out of range (allowed: (0, 1])", safety));
    if (requested_s == 0.0) return safety * limit.critical_s;
    if (!(requested_s > 0.0))
        throw InputError(fmt::format("time_step.value = {} s: must be > 0", requested_s));
    if (requested_s > limit.critical_s)
        throw InputError(fmt::format(
            "time_step.value = {:.4g} s is unstable: the critical step is {:.4g} s (set by the {} "
            "of the lightest particle); use at most {:.4g} s (safety {:g})",
            requested_s, limit.critical_s, limit.governing, safety * limit.critical_s, safety));
    return requested_s;
}

} // namespace oh
