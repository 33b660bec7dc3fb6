#pragma once
// Per-pair interaction numbers from two materials, and the table the contact stage reads them
// from by the two materials' indices (no names or maps in the step).
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace oh {

/// What one pair of materials needs in the step: resolved once, looked up per contact.
struct PairLaw {
    double k_n = 0;    ///< N/m per metre
    double kappa = 0;  ///< K_t / K_n
    double mu = 0;     ///< tan of the friction angle
    double zeta_n = 0; ///< normal damping ratio
    double zeta_t = 0; ///< tangential damping ratio (hertz from a restitution: zeta_n's, LIGGGHTS)
    double mu_r = 0;   ///< rolling friction (Ai et al. types A and C)
    double e_star = 0, g_star = 0; ///< effective moduli of the two materials, Pa (hertz, mindlin)
    /// The dashpots 2 zeta sqrt(m* K) per root of the pair's reduced mass, 2 zeta sqrt(K): a
    /// contact keeps only its sqrt(m*) (Contact::root_m). N s/m per metre per sqrt(kg/m)
    /// (hertz: K per metre of contact radius, the kernel multiplies by sqrt(a)).
    double c_n_per_root_m = 0, c_t_per_root_m = 0;
};

/// Particle-particle pairs pp[a n + b] (symmetric) and particle-wall pairs pw[particle n + wall],
/// n materials.
struct PairTable {
    int n = 0;
    std::vector<PairLaw> pp, pw;
    int particlePair(int a, int b) const { return a * n + b; }
    int wallPair(int particle, int wall) const { return particle * n + wall; }
};

/// Mindlin's no-slip K_t/K_n of two bodies, 4 G*/E* with 1/G* = sum (2 - nu)/G and
/// 1/E* = sum (1 - nu^2)/E (Johnson 1985, sec. 7.2). For one Poisson's ratio, or a rigid second
/// body, it is 2(1-nu)/(2-nu) whatever the moduli: that closed form is returned there, so a
/// scenario of one material keeps its numbers bit for bit.
inline double mindlinRatio(double e1_pa, double nu1, double e2_pa, double nu2)
{
    if (!std::isfinite(e2_pa) || nu1 == nu2) return 2.0 * (1.0 - nu1) / (2.0 - nu1);
    const double g1 = e1_pa / (2.0 * (1.0 + nu1)), g2 = e2_pa / (2.0 * (1.0 + nu2));
    const double inv_g = (2.0 - nu1) / g1 + (2.0 - nu2) / g2;
    const double inv_e = (1.0 - nu1 * nu1) / e1_pa + (1.0 - nu2 * nu2) / e2_pa;
    return 4.0 * inv_e / inv_g;
}

/// A pair's value when the pair gives none: the smaller of the two materials' values, a
/// material without one counting as the [contact] value `fallback` (friction, rolling friction
/// and restitution alike: the weaker surface governs).
inline double smallerOf(const std::optional<double>& a, const std::optional<double>& b, double fallback)
{
    return std::min(a.value_or(fallback), b.value_or(fallback));
}

} // namespace oh
