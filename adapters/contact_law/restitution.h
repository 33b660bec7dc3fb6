#pragma once
// Restitution of the clamped linear spring-dashpot, and its inverse.
//
// With tau = omega t, omega = sqrt(K/m_eff), the overlap obeys d'' + 2 zeta d' + d = 0,
// d(0) = 0, d'(0) = 1. The force K d + C d' is clamped at zero, so contact ends when
// d + 2 zeta d' = 0, before the overlap returns to zero, and the bodies leave with
// e = -d'(tau_e). Solving the three regimes in closed form gives e = exp(-zeta tau_e):
//   zeta < 1: tau_e = phi / b,   b = sqrt(1 - zeta^2), phi = atan2(2 zeta b, 2 zeta^2 - 1)
//   zeta = 1: tau_e = 2          (e = exp(-2) = 0.135)
//   zeta > 1: tau_e = atanh(2 zeta g / (2 zeta^2 - 1)) / g,   g = sqrt(zeta^2 - 1)
// e falls monotonically from 1 (zeta = 0) to 0 (zeta -> infinity, e ~ 1/(4 zeta^2)).

namespace oh {

/// Dimensionless contact duration omega * t_contact of the clamped law.
double clampedContactDuration(double zeta);

/// Coefficient of restitution of the clamped law for damping ratio zeta >= 0.
double clampedRestitution(double zeta);

/// Damping ratio that gives restitution e, 0 < e <= 1 (bisection to 1e-12 in e).
double dampingRatioForRestitution(double e);

} // namespace oh
