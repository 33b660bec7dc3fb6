// A disc on a wall: static weight, and a block-like disc (rotation locked) on an incline.
#include <doctest/doctest.h>

#include "scenes.h"

using namespace oh;
using namespace oh::test;

namespace {

/// Rotation locked: the paper's cap with a limit no moment reaches.
WorldDef lockedRotation()
{
    WorldDef def;
    def.contact.rolling = "paper_reduced";
    def.contact.rolling_limit_mgr = 1e3;
    return def;
}

} // namespace

TEST_CASE("a disc resting on a wall: normal force = m g within 1e-6")
{
    WorldDef def;
    World w = discOnIncline(def, 0.0);
    w.advanceTo(0.5);
    const double mg = w.particles().mass[0] * 9.81;
    REQUIRE(w.contacts().wall.size() == 1);
    CHECK(std::abs(w.contacts().wall[0].f_n / mg - 1.0) < 1e-6);
    CHECK(w.kineticEnergy() < 1e-20);
}

TEST_CASE("rotation locked on an incline: sticks below the wall friction angle")
{
    // phi_w = 30 deg; tan(25 deg) < tan(30 deg).
    World w = discOnIncline(lockedRotation(), deg(25));
    w.advanceTo(0.2);
    const double x0 = w.particles().pos[0].x();
    w.advanceTo(0.7);
    CHECK(std::abs(w.particles().pos[0].x() - x0) < 1e-9);
    CHECK(w.particles().omega[0] == 0.0);
}

TEST_CASE("rotation locked on an incline: slides at g (sin - tan(phi_w) cos) within 1 %")
{
    for (double theta : {35.0, 45.0}) {
        World w = discOnIncline(lockedRotation(), deg(theta));
        w.advanceTo(0.05);  // past the contact's initial transient
        const double v0 = w.particles().vel[0].x(), t0 = w.time();
        w.advanceTo(0.25);
        const double a = (w.particles().vel[0].x() - v0) / (w.time() - t0);
        const double expect = 9.81 * (std::sin(deg(theta)) - std::tan(deg(30)) * std::cos(deg(theta)));
        INFO("theta = " << theta << ": a = " << a << ", expected " << expect);
        CHECK(a == doctest::Approx(expect).epsilon(0.01).scale(0));
    }
}
