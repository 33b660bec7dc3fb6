// The two repose-angle measures on heaps of known slope, and the line fit on points worked by hand.
#include <doctest/doctest.h>

#include <cmath>

#include "run/derived.h"

using namespace oh;

namespace {

constexpr double kR = 1e-3;  // disc radius, m

/// Discs on a square lattice of pitch 2 r filling 0 <= x <= width under a surface y = h0 - tan(theta) x
/// (theta > 0: falling towards +x), at least one row deep.
Particles heap(double theta_deg, double width = 0.2, double h0 = 0.15)
{
    Particles p;
    const double t = std::tan(theta_deg * M_PI / 180.0);
    for (double x = kR; x <= width; x += 2 * kR)
        for (double y = kR; y + kR <= std::max(2 * kR, h0 - t * x); y += 2 * kR) p.addDisc(Vec2(x, y), kR, 3000);
    return p;
}

} // namespace

TEST_CASE("line fit: points worked by hand")
{
    // x mean 1.5, y mean 0.5: Sxy = -1, Sxx = 5, slope -0.2; Syy = 1, residual 1 - 0.2 = 0.8, R^2 = 0.2.
    const SurfaceFit f = fitLine({{0, 1}, {1, 0}, {2, 1}, {3, 0}});
    CHECK(f.angle_deg == doctest::Approx(std::atan(0.2) * 180 / M_PI).epsilon(1e-12));
    CHECK(f.r_squared == doctest::Approx(0.2).epsilon(1e-12));
    CHECK(f.residual_m == doctest::Approx(std::sqrt(0.8 / 4)).epsilon(1e-12));
    // se(slope) = sqrt(0.8 / 2 / 5), through d(angle)/d(slope) = 1 / (1 + slope^2)
    CHECK(f.angle_se_deg == doctest::Approx(std::sqrt(0.08) / 1.04 * 180 / M_PI).epsilon(1e-12));
    CHECK(f.columns == 4);
    CHECK(fitLine({{0, 1}, {1, 0}}).angle_deg == 0.0);  // a run-out heap
}

TEST_CASE("both surface measures recover the slope of a lattice heap, sign included")
{
    const double d = 4 * kR;  // the largest diameter the measures are given
    for (double theta : {30.0, 15.0, -25.0}) {
        Particles p = heap(std::abs(theta));
        if (theta < 0)  // mirrored: rising towards +x
            for (Vec2& x : p.pos) x.x() = 0.2 - x.x();
        const SurfaceFit cols = fitSurface(p, d, 0.15), sampled = fitSurfaceSampled(p, d, 0.15);
        INFO("theta " << theta << ": columns " << cols.angle_deg << " deg, sampled " << sampled.angle_deg << " deg");
        // The lattice steps are 2 r high over a flank 140 mm long: an angle error well below 1 deg.
        CHECK(cols.angle_deg == doctest::Approx(theta).epsilon(0.5 / std::abs(theta)));
        CHECK(sampled.angle_deg == doctest::Approx(theta).epsilon(0.5 / std::abs(theta)));
        CHECK(sampled.r_squared > 0.995);
        // Abscissae one diameter apart over the 70 % of the extent between the trims.
        CHECK(sampled.columns == int(std::floor((sampled.x1_m - sampled.x0_m) / d)) + 1);
        CHECK(sampled.x0_m == doctest::Approx(kR + 0.15 * (0.2 - 2 * kR)));
    }
}

TEST_CASE("the sampled measure takes the highest top within one diameter of each abscissa")
{
    // A flat bed one row deep and one tall disc: the abscissae within one diameter of it see it.
    Particles p = heap(0.0, 0.2, 0.0);
    const double d = 4 * kR;
    const SurfaceFit flat = fitSurfaceSampled(p, d, 0.15);
    CHECK(flat.angle_deg == doctest::Approx(0.0).scale(1e-9));
    CHECK(flat.residual_m == doctest::Approx(0.0).scale(1e-12));
    p.addDisc(Vec2(flat.x0_m + 5 * d + 0.99 * d, 0.05), kR, 3000);  // within d of abscissa 5 and 6 only
    const SurfaceFit spiked = fitSurfaceSampled(p, d, 0.15);
    const int n = spiked.columns;
    // Two of the n points are raised by dh = 0.05 + r - 2 r: the residual's sum of squares is
    // 2 dh^2 less what the line takes up; with the line nearly flat, mean 2 dh / n.
    const double dh = 0.05 - kR;
    const double ss_about_mean = 2 * dh * dh - n * std::pow(2 * dh / n, 2);
    CHECK(spiked.residual_m * spiked.residual_m * n <= ss_about_mean * (1 + 1e-9));
    CHECK(spiked.residual_m * spiked.residual_m * n > 0.9 * ss_about_mean);
}
