// sinCos (adapters/sin_cos.h) against libm: within 1 unit in the last place (or, near a zero of
// sin or cos, of the angle's own rounding) over every quadrant, at the quadrant boundaries, for
// angles a spinning particle reaches; beyond 1e5 rad, libm's own answer. sinCos2, two angles in
// one register, gives each lane sinCos's bits.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "sin_cos.h"

using namespace oh;

namespace {

/// got against want: 1 ulp of want, or 1 ulp of the angle x (what x's own rounding moves the
/// value by, and all any method has near a zero of sin or cos).
bool close(double got, double want, double x)
{
    const auto ulp = [](double v) { return std::nextafter(std::abs(v), INFINITY) - std::abs(v); };
    return std::abs(got - want) <= std::max(ulp(want), ulp(x));
}

} // namespace

TEST_CASE("sinCos: within 1 ulp of libm from -1e5 to 1e5 rad, in every quadrant; libm's own beyond")
{
    std::mt19937_64 rng(5);
    int off = 0;
    for (const double range : {1.0, 10.0, 1e3, 9.9e4}) {
        std::uniform_real_distribution<double> u(-range, range);
        for (int k = 0; k < 20000; ++k) {
            const double x = u(rng);
            double s, c;
            sinCos(x, s, c);
            off += !close(s, std::sin(x), x) + !close(c, std::cos(x), x);
        }
    }
    CHECK(off == 0);
    for (int q = -9; q <= 9; ++q)
        for (const double f : {0.0, 0.25, 0.4999, 0.5001, 0.75}) {
            const double x = (q + f) * M_PI_2;
            double s, c;
            sinCos(x, s, c);
            if (!close(s, std::sin(x), x) || !close(c, std::cos(x), x)) FAIL_CHECK("x = ", x, ": ", s, ", ", c);
        }
    double s, c;
    sinCos(0.0, s, c);
    CHECK(s == 0.0);
    CHECK(c == 1.0);
    sinCos(3e7, s, c);  // beyond the reduction's range
    CHECK(s == std::sin(3e7));
    CHECK(c == std::cos(3e7));
}

TEST_CASE("sinCos2: each lane the bits of sinCos, with either lane beyond the reduction's range")
{
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    int off = 0;
    for (int k = 0; k < 20000; ++k) {
        // Every 100th pair has one lane beyond 1e5 rad (libm's), so both ways through are checked.
        const double x0 = k % 200 == 0 ? 3e7 + k : u(rng), x1 = k % 200 == 100 ? -3e7 - k : u(rng);
        Double2 s, c;
        sinCos2(Double2{x0, x1}, s, c);
        double s0, c0, s1, c1;
        sinCos(x0, s0, c0);
        sinCos(x1, s1, c1);
        off += !same(s[0], s0) + !same(c[0], c0) + !same(s[1], s1) + !same(c[1], c1);
    }
    CHECK(off == 0);
}
