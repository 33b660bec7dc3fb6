#include "export/lammps_mapping.h"

#include <cctype>
#include <cmath>

namespace oh {

double tsujiPrefactor(double e)
{
    return 1.2728 - 4.2783 * e + 11.087 * std::pow(e, 2) - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
           18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double tsujiArgumentForDampingRatio(double zeta)
{
    const double target = 2.0 * zeta;
    double lo = -0.5, hi = 1.0;  // tsujiPrefactor decreases on this interval
    if (!(target <= tsujiPrefactor(lo) && target >= tsujiPrefactor(hi))) return NAN;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (tsujiPrefactor(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

std::string lammpsWallId(const std::string& name)
{
    std::string s;
    for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return s;
}

double lammpsDiscDensity(double mass_kg_m, double radius_m)
{
    return mass_kg_m / (4.0 / 3.0 * M_PI * radius_m * radius_m * radius_m);
}

} // namespace oh
