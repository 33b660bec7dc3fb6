#include "run/janssen.h"

#include <algorithm>
#include <cmath>

namespace oh {

double JanssenBox::verticalPa(double depth_m) const
{
    const double a = c1_per_m * k0;
    const double z = std::max(depth_m, 0.0);
    // Without wall friction the column is hydrostatic: the limit a -> 0.
    return a > 0 ? unit_weight_n_m3 / a * (1.0 - std::exp(-a * z)) : unit_weight_n_m3 * z;
}

JanssenBox janssenBox(double bulk_density_kg_m3, double g_m_s2, double width_m, double mu_wall,
                      double mu_particle, double surface_m)
{
    JanssenBox j;
    j.unit_weight_n_m3 = bulk_density_kg_m3 * g_m_s2;
    j.c1_per_m = 2.0 * mu_wall / width_m;
    j.k0 = 1.0 - std::sin(std::atan(mu_particle));
    j.surface_m = surface_m;
    return j;
}

} // namespace oh
