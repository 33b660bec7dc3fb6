#include "time_step.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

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
    TimeStepLimit lim;
    lim.normal_s = std::min(modeLimit(law.k_n_pp, 0.5 * m, law.zeta_n),
                            modeLimit(law.k_n_pw, m, law.zeta_n));
    lim.tangential_s = INFINITY;
    if (law.friction) {
        const double inv_mt = 1.0 / m + r * r / (iota * m * r * r);
        const double mt_pp = 0.5 / inv_mt, mt_pw = 1.0 / inv_mt;
        lim.tangential_s = std::min(
            modeLimit(law.kappa * law.k_n_pp, mt_pp, law.zeta_t * std::sqrt(0.5 * m / mt_pp)),
            modeLimit(law.kappa * law.k_n_pw, mt_pw, law.zeta_t * std::sqrt(m / mt_pw)));
    }
    const bool normal_governs = lim.normal_s <= lim.tangential_s;
    lim.critical_s = normal_governs ? lim.normal_s : lim.tangential_s;
    lim.governing = normal_governs ? "normal spring-dashpot" : "tangential spring-dashpot";
    return lim;
}

namespace {

/// The law with the largest K_n, kappa and zeta_n over the pairs that can occur: each lowers a
/// mode's limit, so the step it gives is stable for every pair.
ContactLaw stiffestPairs(const ContactLaw& law, const Particles& p, const std::vector<uint8_t>& wall_materials)
{
    const PairTable& t = law.pairs;
    if (t.n == 0) return law;  // a law made by hand, without the table
    std::vector<uint8_t> present(size_t(t.n), 0);
    for (uint8_t m : p.material) present[m] = 1;
    ContactLaw out = law;
    out.k_n_pp = out.k_n_pw = out.kappa = out.zeta_n = 0.0;
    const auto take = [&](const PairLaw& pl, double& k_n) {
        k_n = std::max(k_n, pl.k_n);
        out.kappa = std::max(out.kappa, pl.kappa);
        out.zeta_n = std::max(out.zeta_n, pl.zeta_n);
    };
    for (int a = 0; a < t.n; ++a) {
        if (!present[size_t(a)]) continue;
        for (int b = 0; b < t.n; ++b)
            if (present[size_t(b)]) take(t.pp[size_t(t.particlePair(a, b))], out.k_n_pp);
        for (uint8_t w : wall_materials) take(t.pw[size_t(t.wallPair(a, w))], out.k_n_pw);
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
