#pragma once
// Damping sub-model: a dashpot with ratio zeta of critical, C = 2 zeta sqrt(m_eff K).
// m_eff = m1 m2 / (m1 + m2) for two particles, the particle's mass against a wall.
#include <cmath>

namespace oh {

/// Reduced mass of a pair, kg/m. Pass infinity for a wall (gives m1).
inline double reducedMass(double m1, double m2)
{
    return std::isfinite(m2) ? m1 * m2 / (m1 + m2) : m1;
}

/// Dashpot coefficient, N s/m per metre: C = 2 zeta sqrt(m_eff K).
inline double dashpotCoefficient(double zeta, double m_eff, double k)
{
    return 2.0 * zeta * std::sqrt(m_eff * k);
}

/// Total normal force of the Voigt element, clamped at zero: no tension.
/// overlap_rate_m_s > 0 while the bodies approach.
inline double voigtNormalForce(double spring_force, double c_n, double overlap_rate_m_s)
{
    const double f = spring_force + c_n * overlap_rate_m_s;
    return f > 0.0 ? f : 0.0;
}

} // namespace oh
