#pragma once
// Hertz normal and Mindlin (no-slip) tangential springs for spheres, with dashpots from a
// restitution, as LAMMPS (pair granular hertz/material + mindlin), LIGGGHTS (hertz, tangential
// history) and Lethe implement them. With d the overlap, R* and E* the pair's effective radius
// and modulus, a = sqrt(R* d) is the contact radius, and
//   F_n = (4/3) E* a d                 (k_n = (4/3) E* sqrt(R* d), secant)
//   S_n = dF_n/dd = 2 E* a,   S_t = k_t = 8 G* a
//   1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2   (a rigid wall adds no term)
//   dashpots C = 2 zeta sqrt(m* S) with, from a restitution e (LIGGGHTS "hertz" model; Lethe's
//   theory guide), 2 zeta = -2 sqrt(5/6) beta,  beta = ln e / sqrt(ln^2 e + pi^2).
// The total normal force is not clamped at zero (LIGGGHTS's default, limitForce off): the dashpot
// may pull a little as the overlap closes, and a head-on impact then leaves with the e given.
#include <cmath>

namespace oh {

/// Effective radius R* of two spheres, m: 1/R* = 1/R1 + 1/R2; a flat wall (r2 = infinity): R1.
inline double effectiveRadius(double r1, double r2)
{
    return std::isfinite(r2) ? r1 * r2 / (r1 + r2) : r1;
}

/// Effective shear modulus G*, Pa (Mindlin): 1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2.
inline double effectiveShearModulus(double e1_pa, double nu1, double e2_pa, double nu2)
{
    double inv = 2.0 * (2.0 - nu1) * (1.0 + nu1) / e1_pa;
    if (std::isfinite(e2_pa)) inv += 2.0 * (2.0 - nu2) * (1.0 + nu2) / e2_pa;
    return 1.0 / inv;
}

/// Hertz contact radius a = sqrt(R* d), m.
inline double hertzContactRadius(double r_star_m, double overlap_m) { return std::sqrt(r_star_m * overlap_m); }

/// The factor on the secant spring a: k_n = kHertzNormal E* a.
constexpr double kHertzNormal = 4.0 / 3.0;
/// Tangent normal stiffness S_n = kHertzTangent E* a (what the dashpot and time step use).
constexpr double kHertzTangent = 2.0;
/// Mindlin's tangential stiffness k_t = kMindlin G* a.
constexpr double kMindlin = 8.0;

/// The damping ratio zeta (C = 2 zeta sqrt(m* S)) that gives restitution e, 0 < e <= 1:
/// zeta = -sqrt(5/6) beta, beta = ln e / sqrt(ln^2 e + pi^2).
inline double hertzDampingRatio(double e)
{
    const double l = std::log(e);
    return -std::sqrt(5.0 / 6.0) * l / std::sqrt(l * l + M_PI * M_PI);
}

/// The restitution of damping ratio zeta, the inverse of hertzDampingRatio: beta = -zeta sqrt(6/5),
/// ln e = beta pi / sqrt(1 - beta^2); 0 from beta <= -1 (zeta >= sqrt(5/6)) on.
inline double hertzRestitution(double zeta)
{
    const double beta = -zeta * std::sqrt(6.0 / 5.0);
    return beta <= -1.0 ? 0.0 : std::exp(beta * M_PI / std::sqrt(1.0 - beta * beta));
}

/// Peak overlap of an undamped head-on Hertz impact at closing speed v, m:
/// d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) (Johnson 1985, sec. 11.4).
inline double hertzImpactOverlap(double m_star, double r_star_m, double e_star_pa, double v_m_s)
{
    return std::pow(15.0 * m_star * v_m_s * v_m_s / (16.0 * e_star_pa * std::sqrt(r_star_m)), 0.4);
}

} // namespace oh
