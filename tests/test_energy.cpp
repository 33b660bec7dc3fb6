// The energy balance (adapters/energy_balance.h) against closed forms: a bounce loses (1 - e^2)
// of its impact energy in the normal dashpot, a sliding block loses all its kinetic energy in the
// slider, a launched disc that rolls off loses a third, a floor moving up does the work that lifts
// the disc, a moving frame's force does the work the disc gains, an undamped polygon bouncing on
// the floor keeps its energy; and a settling packing's balance closes within 1 % of the work done.
#include <doctest/doctest.h>

#include "packing.h"
#include "polygon_shape.h"
#include "scenes.h"

using namespace oh;
using namespace oh::test;

namespace {

constexpr double kR = 4e-3;

WorldDef balanced(const std::string& rolling = "none")
{
    WorldDef def;
    def.energy_balance = true;
    def.contact.rolling = rolling;
    return def;
}

double residual(const World& w) { return energyResidual(w.energyBalance(), w.kineticEnergy()); }

/// One disc at height y (m) above a long floor, moving at v.
World discOverFloor(const WorldDef& def, double y, const Vec2& v = Vec2::Zero(), double omega = 0.0)
{
    Particles p;
    p.addDisc(Vec2(0.0, y), kR, def.material.density_kg_m3);
    p.vel[0] = v;
    p.omega[0] = omega;
    return World(def, std::move(p), {{"floor", Vec2(-1.0, 0.0), Vec2(20.0, 0.0), {}}});
}

} // namespace

TEST_CASE("energy: a disc dropped on the floor loses (1 - e^2) of its impact energy in the normal dashpot")
{
    for (double e : {0.3, 0.8}) {
        CAPTURE(e);
        WorldDef def = balanced();
        def.contact.damping = "restitution";
        def.contact.restitution = e;
        const double drop = 0.05;  // m, from rest to the first touch
        World w = discOverFloor(def, kR + drop);
        const double impact = w.particles().mass[0] * 9.81 * drop;
        w.advanceTo(std::sqrt(2 * drop / 9.81) + 0.01);  // past the first bounce, rising again
        REQUIRE(w.particles().vel[0].y() > 0.0);
        REQUIRE(w.contacts().touchingCount() == 0);
        const EnergyBalance& b = w.energyBalance();
        CHECK(b.contacts.normal_dashpot == doctest::Approx((1 - e * e) * impact).epsilon(0.01));
        CHECK(b.gravity == doctest::Approx(-w.particles().mass[0] * 9.81 * (w.particles().pos[0].y() - kR - drop)).epsilon(1e-9));
        CHECK(std::abs(residual(w)) < 0.03 * impact);  // the integrator's error at contact start and end
    }
}

TEST_CASE("energy: a polygon bouncing on the floor undamped and frictionless keeps its energy as its points come and go")
{
    // Corners and faces strike and leave the floor, and the manifold goes from one point to two
    // and back dozens of times. Each point carries half the pair's spring, with one point as with
    // two, so the force is conservative and what is left of the balance is the integrator's error,
    // which falls as dt^2: at most 0.17, 0.008 and 0.001 m g h at time-step safeties 0.2, 0.05 and
    // 0.0125 over these nine drops (measured). A share of 1/count doubled a point's force as its
    // partner left: 0.47 to 1.05 m g h at both finer steps (the hexagon at 0.2 rad, the octagon
    // at 0.05 rad), not falling with dt.
    WorldDef def = balanced();
    def.contact.damping = "none";
    def.contact.tangential = "none";
    def.contact.tangential_damping_ratio = 0.0;
    def.time_step_safety = 0.05;
    for (int sides : {4, 6, 8})
        for (double tilt : {0.05, 0.2, 0.4}) {
            CAPTURE(sides);
            CAPTURE(tilt);
            const double drop = 2e-3;  // m, from the lowest corner to the floor
            World w = polygonOverFloor(def, regularPolygon(sides, 5e-3, tilt), drop);
            const double mgh = w.particles().mass[0] * 9.81 * drop;
            double worst = 0.0;
            int changes = 0, points = 0;
            while (w.time() < 1.0) {
                w.step();
                const int now = w.contacts().wall.empty() ? 0 : w.contacts().wall[0].points;
                changes += now != points;
                points = now;
                worst = std::max(worst, std::abs(residual(w)));
            }
            CHECK(changes >= 20);
            CHECK(worst < 0.02 * mgh);
        }
}

TEST_CASE("energy: a block sliding to rest dissipates its kinetic energy in the slider")
{
    for (const std::string reset : {"spring", "spring_dashpot"}) {
        CAPTURE(reset);
        WorldDef def = balanced("paper_reduced");
        def.contact.slip_reset = reset;
        def.contact.rolling_limit_mgr = 1e3;  // rotation locked: it slides, never rolls
        const double v0 = 0.5;
        World w = discOverFloor(def, kR, Vec2(v0, 0));
        const double ke0 = w.kineticEnergy();
        w.advanceTo(v0 / (9.81 * std::tan(deg(30))) + 0.02);  // stopped: t = v0 / (mu g)
        REQUIRE(std::abs(w.particles().vel[0].x()) < 1e-6);
        const EnergyBalance& b = w.energyBalance();
        CHECK(b.contacts.sliding == doctest::Approx(ke0).epsilon(0.01));
        CHECK(std::abs(b.rotation_cap) < 1e-6 * ke0);  // a locked disc at rest gives the cap nothing
        CHECK(std::abs(residual(w)) < 0.01 * ke0);
    }
}

TEST_CASE("energy: a disc launched sliding rolls off at 2/3 of its speed; the slider took a third of its energy")
{
    for (const std::string reset : {"spring", "spring_dashpot"}) {
        CAPTURE(reset);
        WorldDef def = balanced();
        def.contact.slip_reset = reset;
        const double v0 = 0.5;
        World w = discOverFloor(def, kR, Vec2(v0, 0));
        const double ke0 = w.kineticEnergy();
        w.advanceTo(0.1);
        REQUIRE(w.particles().vel[0].x() == doctest::Approx(2 * v0 / 3).epsilon(1e-3));
        CHECK(w.energyBalance().contacts.sliding == doctest::Approx(ke0 / 3).epsilon(0.01));
        CHECK(std::abs(residual(w)) < 0.01 * ke0);
    }
}

TEST_CASE("energy: a floor moving up at v does the work m g v t that lifts the disc on it")
{
    WorldDef def = balanced();
    Particles p;
    p.addDisc(Vec2(0.0, kR), kR, def.material.density_kg_m3);
    const double v = 0.05;
    WallDef floor{"floor", Vec2(-1.0, 0.0), Vec2(1.0, 0.0), {}};
    floor.motion.velocity_m_s = Vec2(0, v);
    World w(def, std::move(p), {floor});
    w.advanceTo(0.1);  // the disc has taken up the floor's speed
    const double walls0 = w.energyBalance().walls, t0 = w.time();
    w.advanceTo(0.3);
    const double mg = w.particles().mass[0] * 9.81;
    CHECK(w.energyBalance().walls - walls0 == doctest::Approx(mg * v * (w.time() - t0)).epsilon(1e-6));
    CHECK(std::abs(residual(w)) < 0.01 * w.energyBalance().walls);
}

TEST_CASE("energy: a moving frame's forces do the work the particle gains")
{
    WorldDef def = balanced();
    def.gravity_m_s2 = Vec2::Zero();
    Particles p;
    p.addDisc(Vec2(0.1, 0.0), kR, def.material.density_kg_m3);
    World w(def, std::move(p), {});
    FrameMotion heave;
    heave.centre_acceleration_m_s2 = Vec2(0, 2.0);  // the frame accelerates up: the disc falls at 2 m/s^2
    w.setFrameMotion(heave);
    w.advanceTo(0.5);
    const double m = w.particles().mass[0];
    const double fall = 0.0 - w.particles().pos[0].y();
    CHECK(w.energyBalance().frame == doctest::Approx(m * 2.0 * fall).epsilon(1e-9));
    CHECK(w.energyBalance().frame == doctest::Approx(w.kineticEnergy()).epsilon(1e-4));
    FrameMotion roll;  // then turning: centrifugal (work), Coriolis (none) and Euler forces
    roll.omega_rad_s = 0.8;
    roll.alpha_rad_s2 = 0.5;
    w.setFrameMotion(roll);
    w.advanceTo(1.0);
    CHECK(w.energyBalance().frame == doctest::Approx(w.kineticEnergy()).epsilon(1e-4));
}

TEST_CASE("energy: a settling packing's balance closes within 1 % of the work done; removal keeps it")
{
    // Both slip resets: with spring + dashpot the spring stays loaded by the dashpot's force up
    // to parting, which is where the books once lost a third of the work.
    for (const std::string rolling : {"paper_reduced", "epsd"})
    for (const std::string reset : {"spring", "spring_dashpot"}) {
        CAPTURE(rolling);
        CAPTURE(reset);
        LatticeFillDef fill;
        fill.x_max_m = 0.1;
        fill.y_max_m = 0.2;
        fill.count = 150;
        WorldDef def = balanced(rolling);
        def.contact.slip_reset = reset;
        World w(def, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.1, 0.2, false));
        w.advanceTo(0.4);
        const EnergyBalance& b = w.energyBalance();
        INFO("gravity " << b.gravity << " dissipated " << b.dissipated() << " residual " << residual(w));
        REQUIRE(b.gravity > 0.0);
        CHECK(b.dissipated() > 0.5 * b.gravity);
        CHECK(b.contacts.normal_dashpot > 0.0);
        CHECK(b.contacts.tangential_dashpot > 0.0);
        // Under spring + dashpot the two share each sliding step: only their sum is the slider's.
        if (reset == "spring") CHECK(b.contacts.sliding > 0.0);
        else CHECK(b.contacts.sliding + b.contacts.tangential_dashpot > 0.0);
        if (rolling == "epsd") CHECK(b.contacts.rolling_dashpot + b.contacts.rolling_slider > 0.0);
        else CHECK(b.rotation_cap > 0.0);
        CHECK(std::abs(residual(w)) < 0.01 * energyScale(b));
        // Taking particles out moves their kinetic and elastic energy to `removed`.
        const double before = residual(w);
        std::vector<uint8_t> out(w.particles().size(), 0);
        for (size_t i = 0; i < out.size(); i += 7) out[i] = 1;
        w.removeParticles(out);
        CHECK(b.removed > 0.0);
        CHECK(residual(w) == doctest::Approx(before).epsilon(1e-9).scale(energyScale(b)));
    }
}

TEST_CASE("energy: a settling packing of hexagons closes its balance within 1 %, under both slip resets")
{
    // A polygon point carries half the pair's springs, and a point whose feature the manifold
    // loses takes its spring with it: both the parted contacts' and the lost points' springs'
    // energy must be booked (World::partingEnergy, World::lostSpringEnergy). The dashpot-loaded
    // springs of spring + dashpot once left 2 % of the work unbooked.
    for (const std::string reset : {"spring", "spring_dashpot"}) {
        CAPTURE(reset);
        WorldDef def = balanced();
        def.contact.slip_reset = reset;
        def.time_step_s = 2e-6;
        World w(def, hexagonLattice(5), boxWalls(0.06, 0.12, false));
        w.advanceTo(0.15);
        const EnergyBalance& b = w.energyBalance();
        INFO("gravity " << b.gravity << " sliding " << b.contacts.sliding << " residual " << residual(w));
        REQUIRE(b.gravity > 0.0);
        CHECK(b.dissipated() > 0.5 * b.gravity);
        CHECK(std::abs(residual(w)) < 0.01 * energyScale(b));
    }
}
