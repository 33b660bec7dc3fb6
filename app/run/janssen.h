#pragma once
// Janssen's (1895) stress in a bin of width B with wall friction: the vertical stress at depth z
// below the surface, sigma_z = gamma / (C1 K0) (1 - exp(-C1 K0 z)), C1 = 2 tan(phi_w) / B, and
// the wall's normal pressure K0 sigma_z, with Jaky's K0 = 1 - sin(phi_i). The same formula as
// tools/paper_analysis.py's janssen_sigma_z, which the report uses.

namespace oh {

struct JanssenBox {
    double unit_weight_n_m3 = 0; ///< gamma = bulk density x g
    double c1_per_m = 0;         ///< 2 tan(phi_w) / B
    double k0 = 0;               ///< 1 - sin(phi_i)
    double surface_m = 0;        ///< fill height: the depth of the bottom

    /// sigma_z at depth z (m below the surface; 0 above it), Pa.
    double verticalPa(double depth_m) const;
    /// The side wall's normal pressure K0 sigma_z, Pa.
    double sidePa(double depth_m) const { return k0 * verticalPa(depth_m); }
    /// The bottom's pressure: sigma_z at the fill height, Pa.
    double bottomPa() const { return verticalPa(surface_m); }
};

/// From the run's numbers: bulk density (kg/m3), |g| (m/s2), box width (m), wall and particle
/// friction coefficients tan(phi_w) and tan(phi_i), and the settled surface height (m).
JanssenBox janssenBox(double bulk_density_kg_m3, double g_m_s2, double width_m, double mu_wall,
                      double mu_particle, double surface_m);

} // namespace oh
