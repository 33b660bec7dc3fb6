#pragma once
// Tangential sub-model: Voigt element (spring K_t, dashpot C_t) in series with a Coulomb slider,
// |F_t| <= mu F_n. The spring displacement xi is per-contact history, kept while the contact lasts.
// In 2D the tangent is one direction, so xi is a scalar and needs no rotation with the contact.
//
// While sliding, the history is reset so that the contact sits on the slip limit. Two readings:
//   spring         : the spring alone carries mu F_n          (xi = -F_lim / K_t)
//   spring_dashpot : spring plus dashpot carry mu F_n together (xi = -(F_lim + C_t v_t) / K_t),
//                    the Cundall-Strack form used by LAMMPS (pair granular, linear_history).
#include <cmath>

namespace oh {

enum class SlipReset { spring, spring_dashpot };

struct TangentialParams {
    double k_t = 0;     ///< spring, N/m per metre
    double c_t = 0;     ///< dashpot, N s/m per metre
    double mu = 0;      ///< friction coefficient tan(phi)
    SlipReset reset = SlipReset::spring;
};

struct TangentialResult {
    double force;  ///< N/m along the contact tangent, acting on the body whose velocity is v_t
    bool sliding;
};

/// Advances the history xi (m) by the relative tangential velocity v_t (m/s) over dt (s) and
/// returns the tangential force opposing it, capped by mu * f_n.
inline TangentialResult tangentialForce(const TangentialParams& p, double f_n, double v_t,
                                        double dt, double& xi)
{
    xi += v_t * dt;
    const double f = -p.k_t * xi - p.c_t * v_t;
    const double f_max = p.mu * f_n;
    if (std::abs(f) <= f_max) return {f, false};
    const double f_lim = std::copysign(f_max, f);
    xi = (p.reset == SlipReset::spring) ? -f_lim / p.k_t : -(f_lim + p.c_t * v_t) / p.k_t;
    return {f_lim, true};
}

} // namespace oh
