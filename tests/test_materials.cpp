// Materials per particle and per wall, and the per-pair table: the mixed stiffness, a pair's
// restitution and contact duration, each wall pair's friction, and families in a scenario.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "contact_law/restitution.h"
#include "errors.h"
#include "scenario/materials_report.h"
#include "scenario/scenario.h"
#include "temp_scenario.h"
#include "scenes.h"
#include "world_state.h"

using namespace oh;
using namespace oh::test;

namespace {

NamedMaterial material(const std::string& name, double e_pa, double nu, double density = 3000)
{
    return {name, {density, e_pa, nu}, {}, {}, {}};
}

/// Two discs of materials 2 and 3 (ore: 10 MPa, nu 0.3; coal: 4 MPa, nu 0.2, lighter) head-on
/// at 0.1 m/s: what they leave with, and how long they touched.
struct Impact {
    double restitution, duration_s, k_n, m_eff;
};

Impact headOn(WorldDef def)
{
    const double r = 4e-3, v0 = 0.1;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.rolling = "none";
    def.time_step_safety = 0.002;
    if (def.materials.empty()) def.materials = {material("ore", 10e6, 0.3, 3000), material("coal", 4e6, 0.2, 1400)};
    Particles p;
    p.addDisc(Vec2(0.0, 0.0), r, 3000);
    p.addDisc(Vec2(2 * r + 1e-4, 0.0), r, 1400);
    p.material = {2, 3};
    p.vel[0] = Vec2(0.5 * v0, 0);
    p.vel[1] = Vec2(-0.5 * v0, 0);
    const double m0 = p.mass[0], m1 = p.mass[1];
    World w(def, std::move(p), {});
    double touching = 0;
    while (w.time() < 5e-3) {
        w.step();
        for (const Contact& c : w.contacts().particle) touching += c.f_n > 0 ? w.timeStep() : 0.0;
    }
    const auto& q = w.particles();
    // By hand: 1/E* = (1 - 0.09)/10 MPa + (1 - 0.04)/4 MPa; K_n = (pi/4) E*.
    const double e_star = 1.0 / (0.91 / 10e6 + 0.96 / 4e6);
    return {(q.vel[1].x() - q.vel[0].x()) / v0, touching, 0.25 * kPi * e_star, m0 * m1 / (m0 + m1)};
}

} // namespace

TEST_CASE("two discs of different materials: K_n from the mixed E*, the contact lasting tau(zeta) sqrt(m_eff/K_n)")
{
    WorldDef def;
    def.contact.damping_ratio = 0.3;
    const Impact i = headOn(def);
    const double t_c = clampedContactDuration(0.3) * std::sqrt(i.m_eff / i.k_n);
    INFO("duration " << i.duration_s << " s, closed form " << t_c << " s");
    CHECK(i.duration_s == doctest::Approx(t_c).epsilon(0.01));
    CHECK(i.restitution == doctest::Approx(clampedRestitution(0.3)).epsilon(0.01));
    // The stiffness the pair table holds, against the hand formula.
    Particles p;
    p.addDisc(Vec2(0, 0), 4e-3, 3000);
    def.materials = {material("ore", 10e6, 0.3), material("coal", 4e6, 0.2)};
    const World w(def, p, {});
    const PairTable& t = w.law().pairs;
    CHECK(t.pp[size_t(t.particlePair(2, 3))].k_n == doctest::Approx(i.k_n).epsilon(1e-12));
    CHECK(t.pp[size_t(t.particlePair(3, 2))].k_n == t.pp[size_t(t.particlePair(2, 3))].k_n);
    // Mindlin's ratio of the pair, 4 G*/E* with G = E/(2(1+nu)), between the two materials' own.
    const double inv_g = (2 - 0.3) * 2 * 1.3 / 10e6 + (2 - 0.2) * 2 * 1.2 / 4e6;
    const double kappa = 4 * (0.91 / 10e6 + 0.96 / 4e6) / inv_g;
    CHECK(t.pp[size_t(t.particlePair(2, 3))].kappa == doctest::Approx(kappa).epsilon(1e-12));
    CHECK(t.pp[size_t(t.particlePair(2, 2))].kappa == doctest::Approx(2 * 0.7 / 1.7).epsilon(1e-15));
}

TEST_CASE("a pair's restitution is the smaller of its materials' and sets the contact's damping")
{
    WorldDef def;
    def.contact.damping = "restitution";
    def.contact.restitution = 0.9;  // neither material's: the smaller of 0.7 and 0.4 governs
    WorldDef with = def;
    with.materials = {material("ore", 10e6, 0.3, 3000), material("coal", 4e6, 0.2, 1400)};
    with.materials[0].restitution = 0.7;
    with.materials[1].restitution = 0.4;
    const Impact i = headOn(with);
    CHECK(i.restitution == doctest::Approx(0.4).epsilon(0.01));
    const double t_c = clampedContactDuration(dampingRatioForRestitution(0.4)) * std::sqrt(i.m_eff / i.k_n);
    CHECK(i.duration_s == doctest::Approx(t_c).epsilon(0.01));
    // The table: min(0.7, 0.4) for the pair, a material's own against itself, and a material
    // without one (the default) counting as [contact]'s 0.9; a pair given overrides the rule.
    const std::vector<NamedMaterial> m = materialList(def.material, def.wall_material, with.materials);
    const ContactLaw law = resolveContactLawWithMaterials(def.contact, m, {{0, 3, std::nullopt, std::nullopt, 0.8}});
    const PairTable& t = law.pairs;
    CHECK(t.pp[size_t(t.particlePair(2, 3))].zeta_n == doctest::Approx(dampingRatioForRestitution(0.4)));
    CHECK(t.pp[size_t(t.particlePair(2, 2))].zeta_n == doctest::Approx(dampingRatioForRestitution(0.7)));
    CHECK(t.pp[size_t(t.particlePair(0, 2))].zeta_n == doctest::Approx(dampingRatioForRestitution(0.7)));
    CHECK(t.pp[size_t(t.particlePair(0, 0))].zeta_n == doctest::Approx(dampingRatioForRestitution(0.9)));
    CHECK(t.pp[size_t(t.particlePair(3, 0))].zeta_n == doctest::Approx(dampingRatioForRestitution(0.8)));
}

TEST_CASE("a block-like disc slides on walls of two materials, each decelerating it at tan(phi_pair) g within 1 %")
{
    // Two floors far apart: steel (the pair ore-steel given at 25 deg) and a coating whose own
    // friction (12 deg) is below the ore's (34 deg): the smaller governs.
    WorldDef def;
    def.contact.rolling = "paper_reduced";
    def.contact.rolling_limit_mgr = 1e3;  // rotation locked: the disc slides like a block
    def.materials = {material("ore", 10e6, 0.3), material("steel", 200e9, 0.3), material("coating", 1e9, 0.4)};
    def.materials[0].friction_deg = 34;
    def.materials[2].friction_deg = 12;
    def.material_pairs = {{2, 3, 25.0, std::nullopt, std::nullopt}};
    const double r = 4e-3;
    Particles p;
    p.addDisc(Vec2(0.0, r), r, 3000);
    p.addDisc(Vec2(0.0, 1.0 + r), r, 3000);
    p.material = {2, 2};
    p.vel[0] = p.vel[1] = Vec2(1.0, 0.0);
    std::vector<WallDef> walls = {{"steel", Vec2(-1, 0), Vec2(5, 0), {}}, {"coated", Vec2(-1, 1), Vec2(5, 1), {}}};
    walls[0].material = 3;
    walls[1].material = 4;
    World w(def, std::move(p), std::move(walls));
    w.advanceTo(0.02);  // past the landing transient
    const Vec2 v0(w.particles().vel[0].x(), w.particles().vel[1].x());
    const double t0 = w.time();
    w.advanceTo(0.1);
    for (int k = 0; k < 2; ++k) {
        const double a = (v0[k] - w.particles().vel[size_t(k)].x()) / (w.time() - t0);
        const double expect = 9.81 * std::tan(deg(k == 0 ? 25.0 : 12.0));
        INFO("floor " << k << ": deceleration " << a << ", expected " << expect);
        CHECK(a == doctest::Approx(expect).epsilon(0.01));
    }
}

namespace {

const char* kTwoCargoes = R"(
seed = 3
[materials.ore]
density = "3000 kg/m3"
youngs_modulus = "10 MPa"
friction = "34 deg"
[materials.coal]
density = "1400 kg/m3"
youngs_modulus = "5 MPa"
poisson_ratio = 0.25
friction = "28 deg"
[materials.steel]
youngs_modulus = "200 GPa"
[[material_pairs]]
materials = ["coal", "steel"]
friction = "20 deg"
[particles]
count = 200
[[particles.family]]
material = "ore"
fraction = 0.3
radii = ["3 mm"]
fractions = [1.0]
[[particles.family]]
material = "coal"
fraction = 0.7
radii = ["4 mm", "5 mm"]
fractions = [0.5, 0.5]
[container]
width = "150 mm"
height = "200 mm"
wall_material = "steel"
[container.wall_materials]
left = "ore"
)";

} // namespace

TEST_CASE("a scenario with two families and wall materials reads, builds and steps, each family with its radii and density")
{
    const std::string path = writeTempScenario(kTwoCargoes);
    const ScenarioDef sc = loadScenario(path, {});
    std::remove(path.c_str());
    REQUIRE(sc.families.size() == 2);
    const std::vector<NamedMaterial> m = scenarioMaterials(sc);
    REQUIRE(m.size() == 5);
    CHECK(m[2].name == "coal");  // [materials] in name order: coal, ore, steel
    const Particles p = scenarioParticles(sc);
    REQUIRE(p.size() == 200);
    int ore = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const bool is_ore = m[p.material[i]].name == "ore";
        ore += is_ore;
        if (is_ore) CHECK(p.radius[i] == 3e-3);
        else CHECK((p.radius[i] == 4e-3 || p.radius[i] == 5e-3));
        CHECK(m[p.material[i]].name != "steel");
        CHECK(p.mass[i] == doctest::Approx((is_ore ? 3000 : 1400) * kPi * p.radius[i] * p.radius[i]).epsilon(1e-12));
    }
    // 30 % of the count, within 4 binomial standard deviations (sqrt(200 0.3 0.7) = 6.5).
    CHECK(std::abs(ore - 60) < 26);
    for (const WallDef& w : containerWalls(sc)) CHECK(m[w.material].name == (w.name == "left" ? "ore" : "steel"));
    World w(sc.world, p, containerWalls(sc));
    const PairTable& t = w.law().pairs;
    CHECK(std::atan(t.pw[size_t(t.wallPair(2, 4))].mu) == doctest::Approx(deg(20)));  // given
    CHECK(std::atan(t.pw[size_t(t.wallPair(3, 4))].mu) == doctest::Approx(deg(30)));  // ore 34, steel none: [contact]'s 30
    CHECK(std::atan(t.pp[size_t(t.particlePair(2, 3))].mu) == doctest::Approx(deg(28)));  // the smaller
    CHECK(pairTableJson(sc, w.law()).size() == 3 + 2 * 2);  // coal-coal, coal-ore, ore-ore; 2 x (ore, steel) walls
    for (int k = 0; k < 200; ++k) w.step();
    // The materials travel with the state: a checkpoint restores them bit for bit.
    std::stringstream state;
    writeWorldState(state, w);
    World again(sc.world, p, containerWalls(sc));
    readWorldState(state, again, "state");
    CHECK(again.particles().material == w.particles().material);
    CHECK(again.particles().pos == w.particles().pos);
}
