#pragma once
// Normal sub-models. In 2D every disc is a cylinder of unit length, so all stiffnesses and forces
// are per metre of thickness (N/m per m, N per m). hertz_line and hooke are linear in the overlap;
// they differ only in where K_n comes from. hertz, for spheres, is in hertz.h.
#include <cmath>
#include <limits>

namespace oh {

enum class NormalModel {
    hertz_line, ///< K_n = (pi/4) E*, from Young's modulus and Poisson's ratio
    hooke,      ///< K_n given directly
    hertz,      ///< spheres: F_n = (4/3) E* sqrt(R*) d^(3/2), nonlinear (hertz.h)
};

/// Effective modulus of two bodies in contact, Pa: 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2.
/// A rigid body (E = infinity) adds no term.
inline double effectiveModulus(double e1_pa, double nu1, double e2_pa, double nu2)
{
    double inv = (1.0 - nu1 * nu1) / e1_pa;
    if (std::isfinite(e2_pa)) inv += (1.0 - nu2 * nu2) / e2_pa;
    return 1.0 / inv;
}

/// Hertz line contact of two parallel cylinders, linearised: K_n = (pi/4) E*, N/m per metre.
/// The Hertz line load P' relates to the approach by d = (4 P'/(pi E*)) (ln(...) + ...), whose
/// log term varies slowly; dropping it gives the constant stiffness used in 2D DEM
/// (Johnson, Contact Mechanics, 1985, sec. 5.2; the reading of the paper's "Hertz" in scenarios/paper/README.md).
inline double hertzLineStiffness(double e_star_pa) { return 0.25 * M_PI * e_star_pa; }

/// Elastic normal force, N/m: K_n * overlap (overlap > 0 when touching).
inline double normalSpringForce(double k_n, double overlap_m) { return k_n * overlap_m; }

} // namespace oh
