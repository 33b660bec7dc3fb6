// Two discs head-on: restitution of the clamped spring-dashpot, energy, overlap precision,
// refused time steps and blow-ups.
#include <doctest/doctest.h>

#include <fmt/format.h>

#include "contact_geometry.h"
#include "contact_law/restitution.h"
#include "errors.h"
#include "scenes.h"

using namespace oh;

namespace {

/// Relative speed after / before a head-on collision at closing speed v0.
double measuredRestitution(WorldDef def, double* energy_ratio = nullptr)
{
    const double r = 4e-3, v0 = 0.1;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.rolling = "none";
    Particles p;
    p.addDisc(Vec2(0.0, 0.0), r, 3000);
    p.addDisc(Vec2(2 * r + 1e-4, 0.0), r, 3000);
    p.vel[0] = Vec2(0.5 * v0, 0);
    p.vel[1] = Vec2(-0.5 * v0, 0);
    World w(def, std::move(p), {});
    const double e0 = w.kineticEnergy();
    // Until the discs are apart again and moving apart (contact lasts ~1 ms).
    while (w.time() < 5e-3) w.step();
    const auto& q = w.particles();
    if (energy_ratio) *energy_ratio = w.kineticEnergy() / e0;
    return (q.vel[1].x() - q.vel[0].x()) / v0;
}

} // namespace

TEST_CASE("head-on restitution matches the clamped closed form within 1 %")
{
    for (double zeta : {0.05, 0.2, 0.5, 1.0, 2.0}) {
        WorldDef def;
        def.contact.damping_ratio = zeta;
        def.time_step_safety = 0.002;  // the damper term is first order in dt
        const double e = measuredRestitution(def);
        INFO("zeta = " << zeta << ", e = " << e << ", closed form " << clampedRestitution(zeta));
        CHECK(e == doctest::Approx(clampedRestitution(zeta)).epsilon(0.01).scale(0));
    }
}

TEST_CASE("a scenario can ask for a restitution instead of a damping ratio")
{
    WorldDef def;
    def.contact.damping = "restitution";
    def.contact.restitution = 0.6;
    def.time_step_safety = 0.01;
    CHECK(measuredRestitution(def) == doctest::Approx(0.6).epsilon(0.01).scale(0));
}

TEST_CASE("undamped collision conserves kinetic energy within 1e-6")
{
    WorldDef def;
    def.contact.damping = "none";
    def.time_step_safety = 2e-4;
    double ratio = 0;
    measuredRestitution(def, &ratio);
    CHECK(std::abs(ratio - 1.0) < 1e-6);
}

TEST_CASE("overlap of two discs 400 mm from the origin is exact to 1e-9 mm")
{
    const double r = 4e-3, overlap = 1e-7;  // 1e-4 mm
    ContactPoint g{};
    const Vec2 c(0.4, 0.4);
    REQUIRE(discDiscContact(c, r, c + Vec2(2 * r - overlap, 0), r, g));
    CHECK(std::abs(g.overlap - overlap) < 1e-12);
    // Along a diagonal too, through the World's force: F_n = K_n overlap at rest.
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.damping = "none";
    Particles p;
    const Vec2 dir = Vec2(3, 4) / 5;
    p.addDisc(c, r, 3000);
    p.addDisc(c + (2 * r - overlap) * dir, r, 3000);
    World w(def, std::move(p), {});
    REQUIRE(w.contacts().particle.size() == 1);
    const double measured = w.contacts().particle[0].f_n / w.law().k_n_pp;
    CHECK(std::abs(measured - overlap) < 1e-12);
}

TEST_CASE("a time step above the stable limit is refused with the critical value")
{
    WorldDef def;
    Particles p;
    p.addDisc(Vec2(0, 0), 3e-3, 3000);
    World probe(def, p, {});
    const double crit = probe.timeStepLimit().critical_s;
    def.time_step_s = 1.5 * crit;
    try {
        World w(def, p, {});
        FAIL("accepted an unstable step");
    } catch (const InputError& e) {
        const std::string msg = e.what();
        CHECK(msg.find("unstable") != std::string::npos);
        CHECK(msg.find(fmt::format("{:.4g}", crit)) != std::string::npos);
    }
    def.time_step_s = 0.9 * crit;
    CHECK(World(def, p, {}).timeStep() == 0.9 * crit);
}

TEST_CASE("a blow-up stops the run with a diagnosis naming the particle and the step")
{
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    Particles p;
    p.addDisc(Vec2(0, 0), 4e-3, 3000);
    p.addDisc(Vec2(0.0081, 0), 4e-3, 3000);
    p.vel[0] = Vec2(std::nan(""), 0);
    World w(def, p, {});
    CHECK_THROWS_WITH_AS(w.step(), doctest::Contains("particle 0 has a non-finite"), SimulationError);

    // A disc gone bad between two it touches is the one named, not a neighbour it would have
    // handed its NaN through the contacts.
    Particles row;
    for (int k = 0; k < 3; ++k) row.addDisc(Vec2(0.0079 * k, 0), 4e-3, 3000);
    row.vel[1] = Vec2(std::nan(""), 0);
    World touching(def, row, {});
    CHECK_THROWS_WITH_AS(touching.step(), doctest::Contains("particle 1 has a non-finite"), SimulationError);

    // Discs driven together far faster than the stiffness can stop them.
    p.vel[0] = Vec2(200.0, 0);
    p.vel[1] = Vec2(-200.0, 0);
    World fast(def, p, {});
    CHECK_THROWS_WITH_AS(fast.advanceTo(1e-3), doctest::Contains("overlaps particle 1"), SimulationError);
}
