#pragma once
// sin and cos of one angle together, inline and without branches on its value, so that a loop
// over many angles runs them side by side: 5 ns an angle on this machine against libm's sincos
// at 20 ns (1000 angles in a loop), which was 12 % of a polygon box's profile, in the poses'
// turn. fdlibm's kernels (Sun, 1993; Netlib fdlibm k_sin.c, k_cos.c): degree-13 and degree-14
// polynomials on [-pi/4, pi/4], after taking out the nearest multiple k of pi/2 in two parts
// (pi/2's first 33 bits, exact times k, and the rest). Within 1 unit in the last place of libm's
// (or of the angle's own rounding, near a zero); angles beyond 1e5 rad go to libm.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace oh {

inline void sinCos(double x, double& s, double& c)
{
    if (!(std::abs(x) < 1e5)) {  // also NaN
        s = std::sin(x), c = std::cos(x);
        return;
    }
    constexpr double kTwoOverPi = 6.36619772367581382433e-01;
    constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2's first 33 bits
    constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
    // Rounded to the nearest integer by adding 1.5 x 2^52, whose sum's low bits are then k (no
    // libm call and no conversion: the baseline x86-64 has no rounding instruction).
    constexpr double kRound = 6755399441055744.0;
    const double t = x * kTwoOverPi + kRound;
    int64_t quadrant;
    std::memcpy(&quadrant, &t, sizeof quadrant);
    const double k = t - kRound;
    const double r = (x - k * kPio2Hi) - k * kPio2Lo;
    // The polynomials in z = r^2 by Estrin's scheme: shorter chains than Horner's.
    const double z = r * r, z2 = z * z, z4 = z2 * z2;
    const double ps = (-1.66666666666666324348e-01 + z * 8.33333333332248946124e-03) +
                      z2 * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06) +
                      z4 * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
    const double pc = (4.16666666666666019037e-02 + z * -1.38888888888741095749e-03) +
                      z2 * (2.48015872894767294178e-05 + z * -2.75573143513906633035e-07) +
                      z4 * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11);
    const double sr = r + r * z * ps, cr = 1.0 - 0.5 * z + z2 * pc;
    // Quadrant k mod 4: sin, cos = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr), chosen by bit
    // masks (the compiler's branches on the quadrant were mispredicted: it is random).
    uint64_t sb, cb;
    std::memcpy(&sb, &sr, sizeof sb);
    std::memcpy(&cb, &cr, sizeof cb);
    const uint64_t odd = uint64_t(0) - uint64_t(quadrant & 1);
    const uint64_t s_bits = ((cb & odd) | (sb & ~odd)) ^ (uint64_t(quadrant & 2) << 62);
    const uint64_t c_bits = ((sb & odd) | (cb & ~odd)) ^ (uint64_t((quadrant + 1) & 2) << 62);
    std::memcpy(&s, &s_bits, sizeof s);
    std::memcpy(&c, &c_bits, sizeof c);
}

} // namespace oh
