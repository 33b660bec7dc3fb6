// Renumbering the particles along the Z-order curve (WorldDef::reorder_every) changes where they
// sit in memory, not the physics: a collapsing lattice of discs (contacts forming and parting,
// epsd rolling springs, wall contacts) run with a renumbering every few steps ends where the
// same run without it ends, particle by particle through particleIds(). Only the order of each
// particle's force sum differs, so the two agree to rounding grown over the run, not bit for bit.
#include <algorithm>
#include <vector>
#include <doctest/doctest.h>

#include "packing.h"
#include "polygon_shape.h"
#include "space_filling_curve.h"
#include "world.h"

using namespace oh;

namespace {

World collapsingDiscs(int reorder_every)
{
    LatticeFillDef fill;
    fill.x_max_m = 0.2;
    fill.y_max_m = 0.2;
    fill.count = 300;
    WorldDef def;
    def.reorder_every = reorder_every;
    def.gravity_m_s2 = Vec2(0, -98.1);  // ten g: the lattice collapses in few steps
    def.contact.rolling = "epsd";       // a rolling spring, which turns over with its pair
    return World(def, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.2, 0.3, false));
}

/// The largest distance between particle k of `a` (renumbered) and particle particleIds()[k] of
/// `b`, in m; the same for velocities (m/s) and spins times radius (m/s).
struct Difference {
    double pos = 0, vel = 0, spin = 0;
};

Difference difference(const World& a, const World& b)
{
    const Particles &p = a.particles(), &q = b.particles();
    REQUIRE(p.size() == q.size());
    Difference d;
    for (size_t k = 0; k < p.size(); ++k) {
        const size_t id = size_t(a.particleIds()[k]);
        REQUIRE(p.radius[k] == q.radius[id]);
        d.pos = std::max(d.pos, (p.pos[k] - q.pos[id]).norm());
        d.vel = std::max(d.vel, (p.vel[k] - q.vel[id]).norm());
        d.spin = std::max(d.spin, std::abs(p.omega[k] - q.omega[id]) * p.radius[k]);
    }
    return d;
}

double largestSpeed(const World& w)
{
    double v = 0;
    for (const Vec2& x : w.particles().vel) v = std::max(v, x.norm());
    return v;
}

void checkSame(const World& a, const World& b)
{
    const Difference d = difference(a, b);
    // Rounding (1e-16 of a force) grown over some thousand steps of a collapsing packing: the
    // bounds are 1e-9 of a radius (3 mm) and of the largest speed; a pair's spring or a particle
    // mixed up moves things by far more.
    const double v = largestSpeed(b);
    REQUIRE(v > 0.1);
    CHECK(d.pos < 3e-12);
    CHECK(d.vel < 1e-9 * v);
    CHECK(d.spin < 1e-9 * v);
}

} // namespace

TEST_CASE("reorder: the Z-order curve interleaves the cell's bits, x first")
{
    CHECK(mortonCode(0, 0) == 0);
    CHECK(mortonCode(1, 0) == 1);
    CHECK(mortonCode(0, 1) == 2);
    CHECK(mortonCode(1, 1) == 3);
    CHECK(mortonCode(2, 0) == 4);
    CHECK(mortonCode(3, 3) == 15);
    CHECK(mortonCode(0, 4) == 32);
    // Points given row by row over 4 x 2 cells of 1 m, the last two in one cell (ties by key).
    const std::vector<Vec2> points = {{0.0, 0.0}, {1.5, 0.5}, {2.5, 0.5}, {3.5, 0.5},
                                      {0.5, 1.5}, {1.5, 1.5}, {2.5, 1.5}, {3.2, 1.5}, {3.8, 1.5}};
    const std::vector<int32_t> key = {0, 1, 2, 3, 4, 5, 6, 8, 7};
    CHECK(zOrder(points, 1.0, key) == std::vector<int32_t>{0, 1, 4, 5, 2, 3, 6, 8, 7});
}

TEST_CASE("reorder: every few steps, the same run as without, particle by particle")
{
    World plain = collapsingDiscs(0), sorted = collapsingDiscs(7);
    // The lattice's row-by-row numbering is not the curve's: the renumbering moved most particles.
    const std::vector<int32_t>& ids = sorted.particleIds();
    std::vector<int32_t> all = ids;
    std::sort(all.begin(), all.end());
    for (size_t k = 0; k < all.size(); ++k) REQUIRE(all[k] == int32_t(k));
    size_t moved = 0;
    for (size_t k = 0; k < ids.size(); ++k) moved += ids[k] != int32_t(k);
    CHECK(moved > ids.size() / 2);

    plain.advanceTo(0.04), sorted.advanceTo(0.04);
    REQUIRE(plain.contacts().touchingCount() > 200);
    checkSame(sorted, plain);

    // Removing and adding keep the ids the indices of the run without renumbering.
    std::vector<uint8_t> remove_plain(plain.particles().size()), remove_sorted(remove_plain.size());
    for (size_t k = 0; k < remove_sorted.size(); ++k) {
        remove_plain[k] = k % 5 == 0;
        remove_sorted[k] = sorted.particleIds()[k] % 5 == 0;
    }
    plain.removeParticles(remove_plain), sorted.removeParticles(remove_sorted);
    Particles more;
    more.addDisc(Vec2(0.05, 0.25), 0.004, 3000);
    more.addDisc(Vec2(0.15, 0.25), 0.003, 3000);
    plain.addParticles(more), sorted.addParticles(more);
    plain.advanceTo(0.05), sorted.advanceTo(0.05);
    checkSame(sorted, plain);
}

TEST_CASE("reorder: renumbered pairs point from the lower to the higher number, normal and spring with them")
{
    World w = collapsingDiscs(0), r = collapsingDiscs(1);  // r: renumbered after every step, the last too
    w.advanceTo(0.04), r.advanceTo(0.04);
    // Pair (a, b) of w is pair (ids^-1 a, ids^-1 b) of r, turned over when that order is b, a.
    std::vector<int32_t> index_of(r.particleIds().size());
    for (size_t k = 0; k < index_of.size(); ++k) index_of[size_t(r.particleIds()[k])] = int32_t(k);
    size_t touching = 0, turned = 0;
    for (const Contact& c : w.contacts().particle) {
        if (!c.touching) continue;
        int32_t i = index_of[size_t(c.i)], j = index_of[size_t(c.j)];
        const bool turn = i > j;
        if (turn) std::swap(i, j);
        const auto& list = r.contacts().particle;
        const auto it = std::find_if(list.begin(), list.end(), [&](const Contact& d) { return d.i == i && d.j == j; });
        REQUIRE(it != list.end());
        REQUIRE(it->touching);
        ++touching, turned += turn;
        CHECK(std::abs(it->xi[0] - c.xi[0]) <= 1e-6 * std::abs(c.xi[0]) + 1e-15);
        CHECK(std::abs(it->theta_r() - (turn ? -c.theta_r() : c.theta_r())) <= 1e-6 * std::abs(c.theta_r()) + 1e-15);
    }
    CHECK(touching > 200);
    CHECK(turned > touching / 10);
}

TEST_CASE("reorder: out of range and polygons are refused")
{
    Particles p;
    p.addDisc(Vec2(0.05, 0.05), 0.004, 3000);
    WorldDef def;
    def.reorder_every = -1;
    CHECK_THROWS_WITH(World(def, p, boxWalls(0.1, 0.3, false)),
                      doctest::Contains("world.reorder_every = -1: out of range (allowed: 0 = never, or >= 1 steps)"));
    def.reorder_every = 10;
    p.addPolygon(Vec2(0.05, 0.15), regularPolygon(6, 0.004, 0.0), 3000);
    CHECK_THROWS_WITH(World(def, p, boxWalls(0.1, 0.3, false)), doctest::Contains("polygons cannot be reordered"));
}
