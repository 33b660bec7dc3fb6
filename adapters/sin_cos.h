#pragma once
// sin and cos of one angle together (or of two in one register: sinCos2), inline and without
// branches on its value, so that a loop over many angles runs them side by side: 5 ns an angle
// on this machine against libm's sincos at 20 ns (1000 angles in a loop), which was 12 % of a
// polygon box's profile, in the poses' turn. fdlibm's kernels (Sun, 1993; Netlib fdlibm k_sin.c, k_cos.c): degree-13 and degree-14
// polynomials on [-pi/4, pi/4], after taking out the nearest multiple k of pi/2 in two parts
// (pi/2's first 33 bits, exact times k, and the rest). Within 1 unit in the last place of libm's
// (or of the angle's own rounding, near a zero); angles beyond 1e5 rad go to libm.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "double2.h"

namespace oh {

/// The kernel for |x| < 1e5, on one angle (Real double, Bits uint64_t) or two side by side
/// (Double2, UInt2): the same operations lane by lane, so the same bits.
template <class Real, class Bits>
inline void sinCosReduced(Real x, Real& s, Real& c)
{
    constexpr double kTwoOverPi = 6.36619772367581382433e-01;
    constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2's first 33 bits
    constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
    // Rounded to the nearest integer by adding 1.5 x 2^52, whose sum's low bits are then k (no
    // libm call and no conversion: the baseline x86-64 has no rounding instruction).
    constexpr double kRound = 6755399441055744.0;
    const Real t = x * kTwoOverPi + kRound;
    Bits quadrant;
    std::memcpy(&quadrant, &t, sizeof quadrant);
    const Real k = t - kRound;
    const Real r = (x - k * kPio2Hi) - k * kPio2Lo;
    // The polynomials in z = r^2 by Estrin's scheme: shorter chains than Horner's.
    const Real z = r * r, z2 = z * z, z4 = z2 * z2;
    const Real ps = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                    z2 * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                    z4 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
    const Real pc = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                    z2 * (2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                    z4 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11);
    const Real sr = r + r * z * ps, cr = 1.0 - 0.5 * z + z2 * pc;
    // Quadrant k mod 4: sin, cos = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr), chosen by bit
    // masks (the compiler's branches on the quadrant were mispredicted: it is random).
    Bits sb, cb;
    std::memcpy(&sb, &sr, sizeof sb);
    std::memcpy(&cb, &cr, sizeof cb);
    const Bits odd = Bits{} - (quadrant & 1u);
    const Bits s_bits = ((cb & odd) | (sb & ~odd)) ^ ((quadrant & 2u) << 62);
    const Bits c_bits = ((sb & odd) | (cb & ~odd)) ^ (((quadrant + 1u) & 2u) << 62);
    std::memcpy(&s, &s_bits, sizeof s);
    std::memcpy(&c, &c_bits, sizeof c);
}

inline void sinCos(double x, double& s, double& c)
{
    if (!(std::abs(x) < 1e5)) {  // also NaN
        s = std::sin(x), c = std::cos(x);
        return;
    }
    sinCosReduced<double, uint64_t>(x, s, c);
}

/// Two angles at once, lane by lane the bits of sinCos: in SSE2 (or NEON) the pair costs about
/// one angle's time.
inline void sinCos2(Double2 x, Double2& s, Double2& c)
{
    if (!(std::abs(x[0]) < 1e5 && std::abs(x[1]) < 1e5)) {
        double s0, c0, s1, c1;
        sinCos(x[0], s0, c0);
        sinCos(x[1], s1, c1);
        s = Double2{s0, s1}, c = Double2{c0, c1};
        return;
    }
    sinCosReduced<Double2, UInt2>(x, s, c);
}

} // namespace oh
