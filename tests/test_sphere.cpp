// The sphere body and the Hertz / Mindlin laws against closed forms: mass and inertia, a head-on
// impact's duration (undamped) and restitution (damped), one contact driven through loading,
// sliding and unloading, the static overlap, rolling down an incline, the time step's estimate,
// and what the scenario reader and summary make of them.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "run/derived.h"
#include "scenario/scenario.h"
#include "scenes.h"
#include "temp_scenario.h"
#include "time_step.h"
#include "world.h"

using namespace oh;
using oh::test::spheres;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 10e6, kNu = 0.3, kRho = 3000;

/// The formulas, written out here apart from the code under test (rigid walls).
double eStar(bool wall) { return wall ? kE / (1 - kNu * kNu) : kE / (2 * (1 - kNu * kNu)); }
double gStar(bool wall) { return wall ? kE / (2 * (2 - kNu) * (1 + kNu)) : kE / (4 * (2 - kNu) * (1 + kNu)); }
double sphereMass(double r) { return 4.0 / 3.0 * kPi * r * r * r * kRho; }
/// The damping ratio of LIGGGHTS's hertz model for restitution e: -sqrt(5/6) beta.
double zetaOf(double e) { return -std::sqrt(5.0 / 6.0) * std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi); }

/// Two spheres of radius r closing head-on at v0, or one sphere onto a floor: returns the
/// restitution and, in duration_s, how long they touched.
double impact(const WorldDef& def, bool wall, double v0, double* duration_s = nullptr)
{
    const double r = 4e-3;
    Particles p;
    std::vector<WallDef> walls;
    if (wall) {
        p.addDisc(Vec2(0, r + 1e-5), r, kRho, Body::sphere);
        p.vel[0] = Vec2(0, -v0);
        walls.push_back({"floor", Vec2(-1, 0), Vec2(1, 0), {}});
    } else {
        p.addDisc(Vec2(0, 0), r, kRho, Body::sphere);
        p.addDisc(Vec2(2 * r + 1e-5, 0), r, kRho, Body::sphere);
        p.vel[0] = Vec2(0.5 * v0, 0);
        p.vel[1] = Vec2(-0.5 * v0, 0);
    }
    WorldDef d = def;
    d.time_step_s = 1e-6;
    World w(d, std::move(p), std::move(walls));
    double first = -1, last = -1;
    while (w.time() < 4e-3) {
        w.step();
        const bool touching = wall ? !w.contacts().wall.empty() && w.contacts().wall[0].touching
                                   : !w.contacts().particle.empty() && w.contacts().particle[0].touching;
        if (touching) {
            if (first < 0) first = w.time();
            last = w.time();
        }
    }
    if (duration_s) *duration_s = last - first + w.timeStep();
    const auto& q = w.particles();
    return wall ? q.vel[0].y() / v0 : (q.vel[1].x() - q.vel[0].x()) / v0;
}

/// One sphere j at overlap d with sphere i (radius 3 mm, at the origin) or with the floor.
struct SphereRig {
    bool wall;
    double r_i = 3e-3, r_j = 5e-3;
    World w;

    SphereRig(const WorldDef& def, bool against_wall) : wall(against_wall), w(make(def, against_wall)) {}

    World make(const WorldDef& def, bool against_wall) const
    {
        Particles p;
        std::vector<WallDef> walls;
        if (!against_wall) p.addDisc(Vec2(0, 0), r_i, kRho, Body::sphere);
        p.addDisc(Vec2(0, r_i + r_j + 1e-3), r_j, kRho, Body::sphere);
        if (against_wall) walls.push_back({"floor", Vec2(-1, 0), Vec2(1, 0), {}});
        return World(def, std::move(p), std::move(walls));
    }

    int j() const { return wall ? 0 : 1; }
    double rStar() const { return wall ? r_j : r_i * r_j / (r_i + r_j); }
    double mStar() const
    {
        return wall ? sphereMass(r_j) : sphereMass(r_i) * sphereMass(r_j) / (sphereMass(r_i) + sphereMass(r_j));
    }
    /// j above i (or the floor) at overlap d, moving with v_j.
    void set(double d, const Vec2& v_j)
    {
        Particles& p = w.particles();
        p.pos[j()] = Vec2(0, (wall ? r_j : r_i + r_j) - d);
        p.vel[j()] = v_j;
        w.computeForces();
    }
    const Contact& contact() const { return wall ? w.contacts().wall.at(0) : w.contacts().particle.at(0); }
};

bool near(double a, double b) { return std::abs(a - b) <= 1e-10 * std::max(std::abs(a), std::abs(b)); }


} // namespace

TEST_CASE("a sphere has m = (4/3) rho pi r^3 and I = (2/5) m r^2; a disc m = rho pi r^2, I = m r^2 / 2")
{
    Particles p;
    p.addDisc(Vec2(0, 0), 5e-3, kRho, Body::sphere);
    p.addDisc(Vec2(1, 0), 5e-3, kRho);
    CHECK(p.mass[0] == doctest::Approx(sphereMass(5e-3)).epsilon(1e-14).scale(0));
    CHECK(p.inertia[0] == doctest::Approx(0.4 * sphereMass(5e-3) * 25e-6).epsilon(1e-14).scale(0));
    CHECK(p.mass[1] == doctest::Approx(kPi * 25e-6 * kRho).epsilon(1e-14).scale(0));
    CHECK(p.inertia[1] == doctest::Approx(0.5 * kPi * 25e-6 * kRho * 25e-6).epsilon(1e-14).scale(0));
}

TEST_CASE("undamped Hertz impact: lasts 2.87 (m*^2 / (R* E*^2 v))^(1/5) within 1 % and gives e = 1 within 1e-4")
{
    const double r = 4e-3;
    for (bool wall : {false, true})
        for (double v : {0.1, 1.0}) {
            CAPTURE(wall);
            CAPTURE(v);
            double t_c = 0;
            const double e = impact(spheres("none"), wall, v, &t_c);
            const double m_star = wall ? sphereMass(r) : 0.5 * sphereMass(r), r_star = wall ? r : 0.5 * r;
            const double expected = 2.87 * std::pow(m_star * m_star / (r_star * eStar(wall) * eStar(wall) * v), 0.2);
            CHECK(t_c == doctest::Approx(expected).epsilon(0.01).scale(0));
            CHECK(e == doctest::Approx(1.0).epsilon(1e-4).scale(0));
        }
}

TEST_CASE("damped Hertz impact: the restitution is the e given within 0.5 %, at any speed, pair and wall")
{
    for (double e : {0.3, 0.6, 0.9})
        for (bool wall : {false, true})
            for (double v : {0.1, 1.0}) {
                CAPTURE(e);
                CAPTURE(wall);
                CAPTURE(v);
                CHECK(impact(spheres("restitution", e), wall, v) == doctest::Approx(e).epsilon(0.005).scale(0));
            }
}

TEST_CASE("Hertz/Mindlin rig: loading, sliding and tensile unloading of a pair and a wall contact follow the formulas")
{
    const double e = 0.4;
    WorldDef def = spheres("restitution", e);
    def.contact.friction_particle_deg = 20;
    def.contact.friction_wall_deg = 12;
    for (bool wall : {false, true}) {
        CAPTURE(wall);
        const double es = eStar(wall), gs = gStar(wall), mu = std::tan((wall ? 12 : 20) * kPi / 180);
        const Vec2 n(0, 1), t = perp(n);
        {   // Loading: F_n = (4/3) E* sqrt(R*) d^1.5 + 2 zeta sqrt(m* 2 E* sqrt(R* d)) v.
            SphereRig rig(def, wall);
            const double v = 0.02, dt = rig.w.timeStep();
            for (int k = 1; k <= 20; ++k) {
                const double d = 50 * k * v * dt, a = std::sqrt(rig.rStar() * d);
                rig.set(d, -v * n);
                const double f_n = 4.0 / 3.0 * es * a * d + 2 * zetaOf(e) * std::sqrt(rig.mStar() * 2 * es * a) * v;
                CHECK(near(rig.contact().f_n, f_n));
                CHECK(near(rig.w.particles().force[rig.j()].dot(n), f_n));
            }
        }
        for (const std::string reset : {"spring_dashpot", "spring"}) {
            // Sliding at fixed overlap: k_t = 8 G* sqrt(R* d), the dashpot of the same zeta, then mu F_n.
            CAPTURE(reset);
            WorldDef reset_def = def;
            reset_def.contact.slip_reset = reset;
            SphereRig rig(reset_def, wall);
            const double d = 2e-5, v_t = 0.01, dt = rig.w.timeStep(), a = std::sqrt(rig.rStar() * d);
            const double f_n = 4.0 / 3.0 * es * a * d, k_t = 8 * gs * a, c_t = 2 * zetaOf(e) * std::sqrt(rig.mStar() * k_t);
            double xi = 0;
            bool slid = false;
            for (int k = 0; k < 400; ++k) {
                rig.set(d, v_t * t);
                xi += v_t * dt;
                double f_t = -k_t * xi - c_t * v_t;
                if (std::abs(f_t) > mu * f_n) {
                    f_t = std::copysign(mu * f_n, f_t);
                    xi = reset == "spring" ? -f_t / k_t : -(f_t + c_t * v_t) / k_t;
                    slid = true;
                }
                CHECK(near(rig.contact().f_n, f_n));
                CHECK(near(rig.contact().f_t, f_t));
                CHECK(near(rig.contact().xi[0], xi));
            }
            CHECK(slid);
        }
        {   // Separating fast near the end of contact, the dashpot pulls: no clamp (LIGGGHTS's default).
            SphereRig rig(def, wall);
            const double d = 1e-7, v = 0.5, a = std::sqrt(rig.rStar() * d);
            rig.set(d, v * n);
            const double f_n = 4.0 / 3.0 * es * a * d - 2 * zetaOf(e) * std::sqrt(rig.mStar() * 2 * es * a) * v;
            REQUIRE(f_n < 0);
            CHECK(near(rig.contact().f_n, f_n));
            CHECK(rig.contact().f_t == 0.0);  // the slider holds no tension
        }
    }
}

TEST_CASE("a sphere resting on the floor sinks by Hertz's (m g / ((4/3) E* sqrt(r)))^(2/3) within 1e-6")
{
    const double r = 5e-3;
    WorldDef def = spheres("restitution", 0.1);
    def.gravity_m_s2 = Vec2(0, -9.81);
    Particles p;
    p.addDisc(Vec2(0, r), r, kRho, Body::sphere);
    World w(def, std::move(p), {{"floor", Vec2(-1, 0), Vec2(1, 0), {}}});
    w.advanceTo(0.1);
    const double d = std::pow(sphereMass(r) * 9.81 / (4.0 / 3.0 * eStar(true) * std::sqrt(r)), 2.0 / 3.0);
    CHECK(r - w.particles().pos[0].y() == doctest::Approx(d).epsilon(1e-6).scale(0));
}

TEST_CASE("a sphere rolls down an incline without slip at (5/7) g sin(theta) within 1 %")
{
    const double r = 4e-3, s = 0.3;
    WorldDef def = spheres("restitution", 0.3);
    def.gravity_m_s2 = 9.81 * Vec2(s, -std::sqrt(1 - s * s));
    Particles p;
    p.addDisc(Vec2(0, r), r, kRho, Body::sphere);
    World w(def, std::move(p), {{"floor", Vec2(-1, 0), Vec2(20, 0), {}}});
    w.advanceTo(0.05);
    const double v0 = w.particles().vel[0].x();
    w.advanceTo(0.3);
    const double a = (w.particles().vel[0].x() - v0) / 0.25;
    CHECK(a == doctest::Approx(5.0 / 7.0 * 9.81 * s).epsilon(0.01).scale(0));
    CHECK(-w.particles().omega[0] * r == doctest::Approx(w.particles().vel[0].x()).epsilon(1e-3).scale(0));
}

TEST_CASE("Hertz time step: Hertz's stiffness at the peak overlap of an impact at contact.impact_velocity")
{
    const double r = 4e-3, m = sphereMass(r);
    WorldDef def = spheres("none");
    const ContactLaw law = resolveContactLaw(def.contact, def.material, def.wall_material);
    const TimeStepLimit lim = criticalTimeStep(law, m, r, 0.4);
    // Undamped: 2 / w with w^2 = S_n / m_mode, S_n = 2 E* sqrt(R* d_max), d_max from 15 m* v^2 / (16 E* sqrt(R*)).
    const auto mode = [&](bool wall) {
        const double ms = wall ? m : m / 2, rs = wall ? r : r / 2, v = 1.0;
        const double d_max = std::pow(15 * ms * v * v / (16 * eStar(wall) * std::sqrt(rs)), 0.4);
        return 2 / std::sqrt(2 * eStar(wall) * std::sqrt(rs * d_max) / ms);
    };
    CHECK(lim.normal_s == doctest::Approx(std::min(mode(false), mode(true))).epsilon(1e-12).scale(0));
    CHECK(lim.governing.find("1 m/s impact") != std::string::npos);
    // The step goes as v^(-1/5).
    def.contact.impact_velocity_m_s = 32.0;
    const ContactLaw fast = resolveContactLaw(def.contact, def.material, def.wall_material);
    CHECK(criticalTimeStep(fast, m, r, 0.4).critical_s == doctest::Approx(lim.critical_s / 2).epsilon(1e-12).scale(0));
}

TEST_CASE("a sphere scenario: sensors one mean diameter thick by default; summary and check echo the body and laws")
{
    const std::string path = writeTempScenario("[particles]\nbody = \"sphere\"\ncount = 50\n[contact]\nnormal = \"hertz\"\n"
                                       "tangential = \"mindlin\"\ndamping = \"restitution\"\nrestitution = 0.7\n");
    const ScenarioDef sc = loadScenario(path, {});
    CHECK(sc.sensors.walls.thickness_m == doctest::Approx(2 * std::sqrt(meanSquaredRadius(sc.sizes))).epsilon(1e-15).scale(0));
    const nlohmann::json j = scenarioJson(sc);
    CHECK(j["particles"]["body"] == "sphere");
    CHECK(j["contact"]["normal"] == "hertz");
    CHECK(j["contact"]["tangential"] == "mindlin");
    const World w(sc.world, scenarioParticles(sc), containerWalls(sc));
    const nlohmann::json d = derivedJson(sc, w);
    CHECK(d["body"] == "sphere");
    CHECK(d["e_star_particle_pa"].get<double>() == doctest::Approx(eStar(false)).epsilon(1e-12).scale(0));
    CHECK(d["g_star_wall_pa"].get<double>() == doctest::Approx(gStar(true)).epsilon(1e-12).scale(0));
    CHECK(d["restitution_of_law"].get<double>() == doctest::Approx(0.7).epsilon(1e-12).scale(0));
    CHECK_FALSE(d.contains("k_n_particle_n_m"));
    // A thickness given stays.
    const ScenarioDef given = loadScenario(path, {"sensors.thickness=\"1 m\""});
    CHECK(given.sensors.walls.thickness_m == 1.0);
    std::remove(path.c_str());
}
