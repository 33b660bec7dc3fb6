#include "contact_law/restitution.h"

#include <cmath>

namespace oh {

double clampedContactDuration(double zeta)
{
    const double eps = 1e-9;
    if (std::abs(zeta - 1.0) < eps) return 2.0;
    if (zeta < 1.0) {
        const double b = std::sqrt(1.0 - zeta * zeta);
        return std::atan2(2.0 * zeta * b, 2.0 * zeta * zeta - 1.0) / b;
    }
    const double g = std::sqrt(zeta * zeta - 1.0);
    return std::atanh(2.0 * zeta * g / (2.0 * zeta * zeta - 1.0)) / g;
}

double clampedRestitution(double zeta) { return std::exp(-zeta * clampedContactDuration(zeta)); }

double dampingRatioForRestitution(double e)
{
    double lo = 0.0, hi = 1e4;  // e(1e4) ~ 2.5e-9
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (clampedRestitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace oh
