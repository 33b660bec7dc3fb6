// Polygonal particles: exact mass properties, resting and sliding on walls, tipping, momentum in
// a collision, a settled box carrying its weight, and a gas of them against a search of every pair.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "packing.h"
#include "polygon_contact.h"
#include "scenes.h"
#include "wall_sensors.h"

using namespace oh;
using namespace oh::test;

namespace {

PolygonShape rectangle(double w, double h)
{
    return makeShape({Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)});
}

/// One polygon resting on a long floor, gravity tilted by theta (the floor slopes down to +x).
World polygonOnIncline(WorldDef def, const PolygonShape& s, double theta, double lift = 0.0)
{
    def.gravity_m_s2 = 9.81 * Vec2(std::sin(theta), -std::cos(theta));
    return polygonOverFloor(def, s, lift);
}

} // namespace

TEST_CASE("polygon mass properties are exact")
{
    const double a = 0.01;
    const PolygonMass sq = polygonMass({Vec2(0, 0), Vec2(a, 0), Vec2(a, a), Vec2(0, a)});
    CHECK(sq.area == doctest::Approx(a * a).epsilon(1e-14).scale(0));
    CHECK((sq.centroid - Vec2(a / 2, a / 2)).norm() < 1e-16);
    CHECK(sq.polar == doctest::Approx(a * a * a * a / 6).epsilon(1e-12).scale(0));
    for (int n = 3; n <= 8; ++n) {
        const PolygonShape s = regularPolygon(n, 4e-3, 0.3);
        const PolygonMass m = polygonMass(std::vector<Vec2>(s.v, s.v + s.count));
        CHECK(m.area == doctest::Approx(M_PI * 16e-6).epsilon(1e-12).scale(0));
        CHECK(m.centroid.norm() < 1e-15);
    }
    Rng rng(5);
    const PolygonShape irr = irregularPolygon(rng, 7, 4e-3, 1.5, 0.3);
    CHECK(irr.count >= 3);
    CHECK(polygonMass(std::vector<Vec2>(irr.v, irr.v + irr.count)).area == doctest::Approx(M_PI * 16e-6).epsilon(1e-12).scale(0));
}

TEST_CASE("a shape's bytes are its state: the vertices it does not use are zero (checkpoints write shapes as bytes)")
{
    const PolygonShape pentagon = regularPolygon(5, 3e-3, 0.3);
    REQUIRE(pentagon.count == 5);
    const PolygonShape zeros;
    CHECK(std::memcmp(&pentagon.v[5], &zeros.v[5], 3 * sizeof(Vec2)) == 0);
    CHECK(pentagon.zero == 0);
    for (int k = 0; k < kMaxPolygonVertices; ++k) CHECK(zeros.v[k] == Vec2::Zero());
}

TEST_CASE("a square resting flat on a wall: normal force m g within 1e-6, sinks by m g / K_n, no rotation drift")
{
    WorldDef def;
    def.contact.rolling = "none";
    World w = polygonOnIncline(def, rectangle(8e-3, 8e-3), 0.0);
    w.advanceTo(0.3);
    const double angle0 = w.particles().angle[0];
    w.advanceTo(0.8);
    const double mg = w.particles().mass[0] * 9.81;
    REQUIRE(w.contacts().wall.size() == 1);
    CHECK(w.contacts().wall[0].points == 2);
    CHECK(std::abs(w.contacts().wall[0].f_n / mg - 1.0) < 1e-6);
    // A face contact is as stiff as a disc's: each of the two points carries K_n / 2, so the
    // square sinks by m g / K_n (the centroid sits 4 mm above the face).
    CHECK(4e-3 - w.particles().pos[0].y() == doctest::Approx(mg / w.law().k_n_pw).epsilon(1e-2).scale(0));
    CHECK(std::abs(w.particles().angle[0]) < 1e-6);
    CHECK(std::abs(w.particles().angle[0] - angle0) < 1e-9);
}

TEST_CASE("a square striking the floor on a corner, or flat on a face, rebounds at the pair's restitution e")
{
    // Without gravity or friction, straight down: a lone corner point (spring K_n/2, dashpot
    // C/sqrt(2)) and a face's two points (K_n/2 and C/2 each) both keep the pair's damping
    // ratio, so both rebound at e, as a disc does; the contact lasts pi / omega_d, the corner's
    // sqrt(2) times the face's. At time-step safety 0.02 (some 140 to 200 steps in contact) the
    // integrator's error is 1.4 % at e = 0.3, a disc's and a face's alike; at the default 0.2
    // (13 steps) it is 16 %.
    for (double e : {0.3, 0.8}) {
        for (const bool corner : {true, false}) {
            CAPTURE(e);
            CAPTURE(corner);
            WorldDef def;
            def.gravity_m_s2 = Vec2::Zero();
            def.contact.rolling = "none";
            def.contact.tangential = "none";
            def.contact.tangential_damping_ratio = 0.0;
            def.contact.damping = "restitution";
            def.contact.restitution = e;
            def.time_step_safety = 0.02;
            const double v0 = 0.5;  // m/s
            World w = polygonOverFloor(def, regularPolygon(4, 5e-3, corner ? -M_PI / 2 : -M_PI / 4), 1e-4, Vec2(0.0, -v0));
            double t_on = -1, t_off = -1;
            int points = 0;
            while (t_off < 0 && w.time() < 0.05) {
                w.step();
                const bool touching = w.contacts().touchingCount() > 0;
                if (touching && t_on < 0) t_on = w.time(), points = w.contacts().wall[0].points;
                if (!touching && t_on >= 0) t_off = w.time();
            }
            REQUIRE(t_off > 0);
            CHECK(points == (corner ? 1 : 2));
            CHECK(w.particles().vel[0].y() / v0 == doctest::Approx(e).epsilon(0.02));
            CHECK(std::abs(w.particles().vel[0].x()) < 1e-9 * v0);
            CHECK(std::abs(w.particles().omega[0]) < 1e-6);
            const double m = w.particles().mass[0], k = (corner ? 0.5 : 1.0) * w.law().k_n_pw;
            const double zeta = -std::log(e) / std::sqrt(M_PI * M_PI + std::log(e) * std::log(e));
            const double duration = M_PI / (std::sqrt(k / m) * std::sqrt(1 - zeta * zeta));
            CHECK((t_off - t_on) / duration == doctest::Approx(1.0).epsilon(0.05));
        }
    }
}

TEST_CASE("a square on an incline sticks below tan(theta) = mu and slides above it")
{
    WorldDef def;
    def.contact.rolling = "none";
    // phi_w = 30 deg.
    World stick = polygonOnIncline(def, rectangle(8e-3, 8e-3), deg(25));
    stick.advanceTo(0.2);
    const double x0 = stick.particles().pos[0].x();
    stick.advanceTo(0.6);
    CHECK(std::abs(stick.particles().pos[0].x() - x0) < 1e-7);

    World slide = polygonOnIncline(def, rectangle(8e-3, 8e-3), deg(40));
    slide.advanceTo(0.05);
    const double v0 = slide.particles().vel[0].x(), t0 = slide.time();
    slide.advanceTo(0.25);
    const double a = (slide.particles().vel[0].x() - v0) / (slide.time() - t0);
    const double expect = 9.81 * (std::sin(deg(40)) - std::tan(deg(30)) * std::cos(deg(40)));
    CHECK(a == doctest::Approx(expect).epsilon(0.01).scale(0));
}

TEST_CASE("a tall rectangle tips over once its centre of mass passes the corner")
{
    WorldDef def;
    def.contact.rolling = "none";
    def.contact.friction_wall_deg = 60;  // no sliding: tipping alone
    // Width 4 mm, height 16 mm: tips at tan(theta) = 4/16, theta = 14.0 deg.
    World stands = polygonOnIncline(def, rectangle(4e-3, 16e-3), deg(11));
    stands.advanceTo(0.5);
    CHECK(std::abs(stands.particles().angle[0]) < 1e-3);
    World tips = polygonOnIncline(def, rectangle(4e-3, 16e-3), deg(17));
    tips.advanceTo(0.5);
    CHECK(std::abs(tips.particles().angle[0]) > 0.5);
}

TEST_CASE("two polygons, or a polygon and a disc, colliding conserve momentum to 1e-9 (damping off)")
{
    for (bool with_disc : {false, true}) {
        INFO("with a disc: " << with_disc);
        WorldDef def;
        def.gravity_m_s2 = Vec2::Zero();
        def.contact.damping = "none";
        def.contact.rolling = "none";
        Particles p;
        p.addPolygon(Vec2(0, 0), regularPolygon(5, 4e-3, 0.1), 3000);
        if (with_disc) p.addDisc(Vec2(0.0095, 0.002), 4e-3, 3000);
        else p.addPolygon(Vec2(0.0095, 0.002), regularPolygon(6, 4e-3, 0.7), 3000);
        p.vel[0] = Vec2(0.2, 0.01);
        p.vel[1] = Vec2(-0.2, 0);
        p.omega[0] = 3.0;
        World w(def, std::move(p), {});
        auto momentum = [&](Vec2& lin, double& ang) {
            const Particles& q = w.particles();
            lin.setZero();
            ang = 0;
            for (size_t i = 0; i < q.size(); ++i) {
                lin += q.mass[i] * q.vel[i];
                ang += cross(q.pos[i], q.mass[i] * q.vel[i]) + q.inertia[i] * q.omega[i];
            }
        };
        Vec2 l0, l1;
        double a0, a1;
        momentum(l0, a0);
        bool touched = false;
        while (w.time() < 0.05) {
            w.step();
            touched |= w.contacts().touchingCount() > 0;
        }
        momentum(l1, a1);
        CHECK(touched);
        CHECK((l1 - l0).norm() < 1e-9 * l0.norm());
        CHECK(std::abs(a1 - a0) < 1e-9 * std::abs(a0));
    }
}

TEST_CASE("a settled box of polygons: bottom normal + side shear = weight within 0.1 %" * doctest::test_suite("slow"))
{
    LatticeFillDef fill;
    fill.x_max_m = 0.1;
    fill.y_max_m = 0.4;
    fill.count = 150;
    const Particles sites = latticeFill(fill, SizeDistributionDef{});
    // Seeds 2 and 5 kept one caged hexagon spinning (1e-7 and 5e-6 J/m at 1.5 s, 4 of 15 seeds)
    // while a manifold's points shared the pair's spring by their count (README, "Polygons").
    for (const uint64_t seed : {12, 2, 5}) {
        CAPTURE(seed);
        Particles p;
        Rng rng(seed);
        for (size_t i = 0; i < sites.size(); ++i)
            p.addPolygon(sites.pos[i], regularPolygon(6, sites.radius[i], 2 * M_PI * rng.uniform()), 3000);
        WorldDef def;
        def.contact.rolling = "none";
        World w(def, std::move(p), boxWalls(0.1, 0.4, false));
        w.advanceTo(1.5);
        REQUIRE(w.kineticEnergy() < 1e-10);
        WallSensors sensors(w, WallSensorDef{});
        sensors.reset(w.time());
        for (int k = 0; k < 200; ++k) {
            w.step();
            sensors.observe(w);
        }
        const double carried = sensors.profile(0, w.time()).normal_force_n - sensors.profile(1, w.time()).shear_force_n -
                               sensors.profile(2, w.time()).shear_force_n;
        INFO("kinetic energy " << w.kineticEnergy() << " J/m");
        CHECK(std::abs(carried / (w.totalMass() * 9.81) - 1.0) < 1e-3);
    }
}

TEST_CASE("the paper's cap M_lim = alpha m g r is each disc's own, no polygon's, and none without the paper's law")
{
    WorldDef def;
    def.contact.rolling = "paper_literal";
    def.contact.rolling_limit_mgr = 1.5;
    def.gravity_m_s2 = Vec2(0.0, -9.0);
    Particles p;
    p.addDisc(Vec2(0.01, 0.01), 3e-3, 3000.0, Body::disc);
    p.addDisc(Vec2(0.03, 0.01), 5e-3, 3000.0, Body::disc);
    p.addPolygon(Vec2(0.06, 0.01), rectangle(8e-3, 8e-3), 3000.0);
    const std::vector<WallDef> walls = {{"floor", Vec2(-1.0, 0.0), Vec2(1.0, 0.0), {}}};
    World w(def, p, walls);
    for (size_t i = 0; i < 2; ++i)
        CHECK(w.rotationLimit(i) == doctest::Approx(1.5 * p.mass[i] * 9.0 * p.radius[i]).epsilon(1e-14).scale(0));
    CHECK(w.rotationLimit(2) == 0.0);
    // A tilt turns gravity, not g: the cap stays alpha m |g| r.
    w.setGravity(9.0 * Vec2(std::sin(0.2), -std::cos(0.2)));
    CHECK(w.rotationLimit(1) == doctest::Approx(1.5 * p.mass[1] * 9.0 * p.radius[1]).epsilon(1e-14).scale(0));
    def.contact.rolling = "none";
    CHECK(World(def, p, walls).rotationLimit(0) == 0.0);
}

TEST_CASE("a square resting flat on a wall away from the origin: its wall contact acts below its centre, at half the overlap")
{
    // Two points of equal force at the face's corners: the resultant acts midway (the sensors
    // bin a wall's force where it acts).
    WorldDef def;
    def.contact.rolling = "none";
    Particles p;
    p.addPolygon(Vec2(0.05, 4e-3), rectangle(8e-3, 8e-3), def.material.density_kg_m3);
    World w(def, std::move(p), {{"floor", Vec2(-1.0, 0.0), Vec2(1.0, 0.0), {}}});
    w.advanceTo(0.8);
    REQUIRE(w.contacts().wall.size() == 1);
    const WallContact& c = w.contacts().wall[0];
    REQUIRE(c.points == 2);
    const double sink = 4e-3 - w.particles().pos[0].y();
    CHECK(std::abs(c.point.x() - w.particles().pos[0].x()) < 1e-9);
    CHECK(c.point.y() == doctest::Approx(-0.5 * sink).epsilon(1e-3).scale(0));
    CHECK((c.normal - Vec2(0.0, 1.0)).norm() < 1e-12);
}

TEST_CASE("rolling resistance leaves polygons alone: hexagons fall the same with epsd as without, energy books included")
{
    // Rolling acts between discs and between a disc and a wall; a polygon contact's second
    // slot is its second point's spring, never a rolling spring (Contact::theta_r()).
    const Particles p = hexagonLattice(3);
    const auto run = [&](const char* rolling) {
        WorldDef def;
        def.contact.rolling = rolling;
        def.energy_balance = true;
        def.time_step_s = 2e-6;
        World w(def, p, boxWalls(0.06, 0.12, false));
        w.advanceTo(0.1);
        return w;
    };
    const World none = run("none"), epsd = run("epsd");
    REQUIRE(none.contacts().touchingCount() > 20);
    CHECK(none.energyBalance().contacts.sliding != 0.0);  // contacts slid and parted: the books were used
    CHECK(std::memcmp(&none.energyBalance(), &epsd.energyBalance(), sizeof(EnergyBalance)) == 0);
    CHECK(none.particles().pos == epsd.particles().pos);
}

TEST_CASE("the outlines' boxes, as turned, reject a candidate pair only when the outlines' boxes are apart")
{
    // Squares of half-side h = 1 mm: bounding circles of radius sqrt(2) h, so these pairs have
    // overlapping circles and are told apart by their boxes alone (a thousandth of h either side).
    const double h = 1e-3, e = 1e-6, d = std::sqrt(2.0) * h;
    const PolygonShape square = makeShape({Vec2(-h, -h), Vec2(h, -h), Vec2(h, h), Vec2(-h, h)});
    const auto overlap = [&](const Vec2& at, double angle, bool disc) {
        Particles p;
        p.addPolygon(Vec2(0, 0), square, 3000);
        if (disc) p.addDisc(at, h, 3000);
        else p.addPolygon(at, square, 3000);
        p.angle[0] = angle;
        const Box2dPolygons polygons(p, 1e3);
        CHECK(polygons.boxesOverlap(0, 1) == polygons.boxesOverlap(1, 0));  // each order on its own
        return polygons.boxesOverlap(0, 1);
    };
    for (const bool disc : {false, true}) {
        INFO("the second a disc: " << disc);
        for (const Vec2& dir : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
            INFO("direction " << dir.transpose());
            CHECK(overlap((2 * h - e) * dir, 0.0, disc));
            CHECK_FALSE(overlap((2 * h + e) * dir, 0.0, disc));
            // Turned by 45 degrees the first square's box reaches sqrt(2) h.
            CHECK(overlap((h + d - e) * dir, M_PI / 4, disc));
            CHECK_FALSE(overlap((h + d + e) * dir, M_PI / 4, disc));
        }
    }
}

TEST_CASE("a thin rectangle turning in place strikes a disc beyond its box's first reach: the tree follows the outline")
{
    // In a world with polygons the tree boxes each polygon by its outline's box, which grows and
    // shrinks as the outline turns with its centre still: a rectangle 2 x 20 mm, upright, its box
    // +-1 mm wide, turning towards a disc whose box begins 4 mm away. Unless the tree reinserts
    // it as it turns, the pair is never a candidate and the tip passes through the disc.
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.damping = "none";
    def.contact.rolling = "none";
    const double w = 1e-3, l = 10e-3, r = 2e-3;
    Particles p;
    p.addPolygon(Vec2(0, 0), makeShape({Vec2(-w, -l), Vec2(w, -l), Vec2(w, l), Vec2(-w, l)}), 3000);
    p.addDisc(Vec2(6e-3, 0), r, 3000);
    p.omega[0] = 20.0;  // the lower tip swings towards +x
    World w_(def, std::move(p), {});
    REQUIRE(w_.contacts().particle.empty());  // not a candidate at first: the boxes are apart
    bool touched = false;
    while (w_.time() < 0.1) {
        w_.step();
        touched |= w_.contacts().touchingCount() > 0;
    }
    const Particles& q = w_.particles();
    CHECK(touched);
    CHECK(q.vel[1].x() > 0.01);  // pushed away along +x (the tip's speed is 0.2 m/s)
    const Vec2 momentum = q.mass[0] * q.vel[0] + q.mass[1] * q.vel[1];
    CHECK(momentum.norm() < 1e-9 * q.mass[1] * q.vel[1].norm());
}

TEST_CASE("the tree boxes a polygon by its outline as turned: a candidate pair comes and goes as the box sweeps past a disc")
{
    // The same rectangle turning freely; a disc off its diagonal, beyond the tip's circle (10.05 mm
    // against 10.3 mm), so never touched. The outline's box reaches the disc's near 45 degrees and
    // leaves it again near 90: the pair must appear and vanish. A tree boxing the bounding circle
    // would hold the pair throughout; one never reinserting as the outline turns, never.
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    const double w = 1e-3, l = 10e-3;
    Particles p;
    p.addPolygon(Vec2(0, 0), makeShape({Vec2(-w, -l), Vec2(w, -l), Vec2(w, l), Vec2(-w, l)}), 3000);
    p.addDisc(Vec2(8e-3, 8e-3), 1e-3, 3000);
    p.omega[0] = 10.0;
    World world(def, std::move(p), {});
    bool seen = false, gone = false;
    while (world.particles().angle[0] < 0.5 * M_PI) {
        world.step();
        const bool candidate = !world.contacts().particle.empty();
        seen |= candidate;
        gone |= seen && !candidate;
        REQUIRE(world.contacts().touchingCount() == 0);
    }
    CHECK(seen);
    CHECK(gone);
}

TEST_CASE("a gas of spinning polygons: the world's touching pairs are exactly those a search of every pair finds")
{
    // Pairs come within reach, part, turn and come back, and bodies leave their boxes in the
    // tree: each step, every pair of bodies is searched afresh from the positions the step
    // ended with (no tree, no hint), and must touch exactly where the world's candidate pair
    // touched (its tree, its outlines' boxes, its cached faces).
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.rolling = "none";
    Particles p;
    Rng rng(3);
    for (int row = 0; row < 8; ++row)
        for (int col = 0; col < 8; ++col) {
            const Vec2 at(0.006 + 0.011 * col, 0.006 + 0.011 * row);
            const int kind = (row + col) % 3;
            if (kind == 0) p.addPolygon(at, rectangle(0.009, 0.003), 3000, 2 * M_PI * rng.uniform());
            else if (kind == 1) p.addPolygon(at, regularPolygon(6, 4e-3, 2 * M_PI * rng.uniform()), 3000);
            else p.addPolygon(at, irregularPolygon(rng, 6, 4e-3, 1.6, 0.4), 3000);
            p.vel.back() = Vec2(rng.uniform() - 0.5, rng.uniform() - 0.5);  // m/s
            p.omega.back() = 200.0 * (rng.uniform() - 0.5);                 // rad/s
        }
    World w(def, std::move(p), boxWalls(0.09, 0.09, true));
    const size_t n = w.particles().size();
    std::vector<uint8_t> held(n * n);
    int touching = 0;
    for (int step = 0; step < 3000; ++step) {
        w.step();
        const Particles& q = w.particles();
        const Box2dPolygons fresh(q, 1e3);
        std::fill(held.begin(), held.end(), 0);
        for (const Contact& c : w.contacts().particle) held[size_t(c.i) * n + size_t(c.j)] = c.points > 0 ? 2 : 1;
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j) {
                const bool touches = particleManifold(q, int(i), int(j), fresh).count > 0;
                if (touches != (held[i * n + j] == 2))
                    FAIL_CHECK("step ", step, ": pair ", i, "-", j, " touches ", touches, ", in the world's list ", held[i * n + j] > 0,
                               " touching ", held[i * n + j] == 2);
                touching += touches;
            }
    }
    CHECK(touching > 1000);
}
