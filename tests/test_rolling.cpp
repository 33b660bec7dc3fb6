// Rolling on an incline: free discs, the paper's cap in both readings, and the sliding-to-rolling
// transition on a flat floor.
#include <doctest/doctest.h>

#include "scenes.h"

using namespace oh;
using namespace oh::test;

namespace {

double accelerationDownSlope(World& w, double t_start, double t_end)
{
    w.advanceTo(t_start);
    const double v0 = w.particles().vel[0].x(), t0 = w.time();
    w.advanceTo(t_end);
    return (w.particles().vel[0].x() - v0) / (w.time() - t0);
}

WorldDef cap(const char* model, double alpha)
{
    WorldDef def;
    def.contact.rolling = model;
    def.contact.rolling_limit_mgr = alpha;
    return def;
}

} // namespace

TEST_CASE("a free disc rolls down an incline at (2/3) g sin(theta) within 1 %")
{
    const double theta = std::asin(0.3);
    World w = discOnIncline(cap("none", 0.0), theta);
    const double a = accelerationDownSlope(w, 0.05, 0.3);
    CHECK(a == doctest::Approx(2.0 / 3.0 * 9.81 * 0.3).epsilon(0.01).scale(0));
    // Rolling without slip: v = omega r.
    const auto& p = w.particles();
    CHECK(-p.omega[0] * p.radius[0] == doctest::Approx(p.vel[0].x()).epsilon(1e-3).scale(0));
}

TEST_CASE("paper cap: the disc stays put for sin(theta) < alpha")
{
    World w = discOnIncline(cap("paper_reduced", 0.3), std::asin(0.25));
    w.advanceTo(0.2);
    const Vec2 x0 = w.particles().pos[0];
    w.advanceTo(0.6);
    CHECK((w.particles().pos[0] - x0).norm() < 1e-9);
    CHECK(w.particles().omega[0] == 0.0);
    CHECK(w.particles().locked[0] == 1);
}

TEST_CASE("paper cap, reduced reading: rolls at (2/3) g (sin(theta) - alpha) within 1 %")
{
    const double alpha = 0.3, s = 0.5;
    World w = discOnIncline(cap("paper_reduced", alpha), std::asin(s));
    const double a = accelerationDownSlope(w, 0.05, 0.3);
    CHECK(a == doctest::Approx(2.0 / 3.0 * 9.81 * (s - alpha)).epsilon(0.01).scale(0));
}

TEST_CASE("paper cap, literal reading: alpha < sin(theta) < 3 alpha has no consistent motion")
{
    // Rolling needs a moment m g r sin/3 < M_lim (so it locks), locked it needs m g r sin > M_lim
    // (so it unlocks): it neither rolls freely nor sticks; the mean acceleration lies between
    // the reduced rule's and free rolling's.
    const double alpha = 0.3, s = 0.5;
    World w = discOnIncline(cap("paper_literal", alpha), std::asin(s));
    const double a = accelerationDownSlope(w, 0.05, 0.3);
    long locked_steps = 0, steps = 0;
    for (int k = 0; k < 2000; ++k, ++steps) {
        w.step();
        locked_steps += w.particles().locked[0];
    }
    CHECK(locked_steps > 0);
    CHECK(locked_steps < steps);
    CHECK(a > 0.0);
    CHECK(a < 2.0 / 3.0 * 9.81 * s);
}

TEST_CASE("a disc launched sliding on a flat floor ends up rolling at 2/3 of its launch speed")
{
    WorldDef def = cap("none", 0.0);
    World w = discOnIncline(def, 0.0);
    w.advanceTo(0.05);  // settle onto the floor
    const double v0 = 0.5;
    w.particles().vel[0].x() = v0;
    w.advanceTo(0.5);
    const auto& p = w.particles();
    CHECK(p.vel[0].x() == doctest::Approx(2.0 / 3.0 * v0).epsilon(0.01).scale(0));
    CHECK(-p.omega[0] * p.radius[0] == doctest::Approx(p.vel[0].x()).epsilon(1e-3).scale(0));
}

TEST_CASE("Ai type A constant torque decelerates a rolling disc on a flat floor")
{
    // M_r = mu_r r m g opposes rolling: (I + m r^2) omega' = -mu_r r m g -> a = -(2/3) mu_r g.
    WorldDef def = cap("constant_torque", 0.0);
    def.contact.rolling_friction = 0.05;
    World w = discOnIncline(def, 0.0);
    w.advanceTo(0.05);
    auto& p = w.particles();
    p.vel[0].x() = 0.3;
    p.omega[0] = -0.3 / p.radius[0];
    const double a = accelerationDownSlope(w, 0.1, 0.4);
    CHECK(a == doctest::Approx(-2.0 / 3.0 * 0.05 * 9.81).epsilon(0.01).scale(0));
}
