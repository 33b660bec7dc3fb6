// The broadphase's read-only "does this body leave its fat box" test (World::findPairs runs it on
// all threads) must give Box2D's own MoveProxy decision in every case, or a pair would be missed
// (a reinsertion skipped) or the tree would differ from the one-call-per-body history.
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include "box2d_broadphase.h"

using namespace oh;

TEST_CASE("leaves() and leavingCircles() give MoveProxy's decision: still inside, left, and a fat box grown too large")
{
    // Near the origin, and 150 m from it, where a float's rounding (1e-3 tree units) is a
    // hundredth of the margin: leavingCircles's stay box must allow for it.
    for (const double offset : {0.0, 150.0}) {
        CAPTURE(offset);
        const double skin = 1e-3, r = 3e-3;
        Box2dBroadphase bp(skin);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> step(-1.0, 1.0);
        int agree = 0, reinserted = 0, kept = 0;
        // Arrays indexed by particle, as the World's: leavingCircles reads particle i's stay box.
        std::vector<int> proxies(20);
        std::vector<Vec2> centres(20), moves(20);
        std::vector<double> radii(20, r);
        std::vector<uint8_t> flags(20, 2);
        for (int body = 0; body < 20; ++body) {
            Vec2 c(offset + 0.01 * body, offset + 0.2);
            const int proxy = proxies[size_t(body)] = bp.add(body, c - Vec2(r, r), c + Vec2(r, r));
            for (int k = 0; k < 400; ++k) {
                // Small jitter most of the time; now and then a fast move (a displacement that
                // fattens the box along the motion), then stops that let the fat box outgrow the
                // huge box.
                const double scale = k % 50 == 0 ? 20 * skin : (k % 7 == 0 ? 2 * skin : 0.2 * skin);
                const Vec2 d(scale * step(rng), scale * step(rng));
                c += d;
                const Vec2 lo = c - Vec2(r, r), hi = c + Vec2(r, r);
                const bool predicted = bp.leaves(proxy, lo, hi, d);
                // The range form World::findPairs calls, on this one body (displacement 1 s x d).
                const size_t b = size_t(body);
                centres[b] = c, moves[b] = d, flags[b] = 2;
                const bool any = bp.leavingCircles(b, b + 1, proxies.data(), centres.data(), radii.data(), moves.data(), 1.0,
                                                   flags.data());
                if (flags[b] != predicted || any != predicted) FAIL_CHECK("body ", body, " move ", k, ": leavingCircles differs");
                const bool moved = bp.move(proxy, lo, hi, d);
                agree += predicted == moved;
                (moved ? reinserted : kept) += 1;
                if (predicted != moved) FAIL_CHECK("body ", body, " move ", k, ": leaves() ", predicted, ", MoveProxy ", moved);
            }
        }
        CHECK(agree == 20 * 400);
        // Both answers occur often, so the comparison means something.
        CHECK(reinserted > 1000);
        CHECK(kept > 1000);
    }
}

namespace {

/// A place for an edge sweep, at random: a skin of 1e-4 to 1e-2 m, a radius of 1 to 11 skins,
/// up to 1000 m from the origin, and a float's spacing there in metres.
struct SweepPlace {
    double skin, r;
    Vec2 at;
    double spacing(const Box2dBroadphase& bp) const
    {
        return std::ldexp(1.0, std::ilogb(std::max(at.x(), at.y()) * bp.unitsPerMetre()) - 23) / bp.unitsPerMetre();
    }
};

SweepPlace sweepPlace(std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SweepPlace s;
    s.skin = 1e-4 * std::pow(100.0, u(rng));
    s.r = s.skin * (1 + 10 * u(rng));
    s.at = Vec2(1000 * u(rng), 500 * u(rng));
    return s;
}

} // namespace

TEST_CASE("leavingCircles: at the fat box's edges, where floats round, still Box2D's answer")
{
    // Far from the origin a tree unit's float spacing is 1e-4 to 1e-2 of the margin: centres are
    // swept across each edge in steps of a thousandth of that spacing. The edges: the tight box
    // leaving the fat box (+-1 margin on either axis), and a fat box stretched by a fast move
    // becoming 4 margins too big as the body stops (the huge box's test). Skins, radii, places and
    // stretches at random.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec2 still(0, 0);
    int differ = 0, left = 0, stayed = 0;
    for (int start = 0; start < 48; ++start) {
        const SweepPlace place = sweepPlace(rng);
        const double skin = place.skin, r = place.r;
        Box2dBroadphase bp(skin);
        const Vec2 at = place.at;
        const double spacing = place.spacing(bp);
        const auto sweep = [&](int proxy, const Vec2& from, const Vec2& along) {
            for (int k = -3000; k <= 3000; ++k) {
                const Vec2 c = from + 1e-3 * spacing * k * along;
                uint8_t moved = 2;
                bp.leavingCircles(0, 1, &proxy, &c, &r, &still, 1.0, &moved);
                const bool exact = bp.leaves(proxy, c - Vec2(r, r), c + Vec2(r, r), still);
                differ += moved != exact;
                (exact ? left : stayed) += 1;
            }
        };
        const int proxy = bp.add(0, at - Vec2(r, r), at + Vec2(r, r));
        for (const Vec2& edge : {Vec2(skin, 0), Vec2(-skin, 0), Vec2(0, skin), Vec2(0, -skin)}) {
            sweep(proxy, at + edge, edge / skin);
            // Reinserted after a move of 2 margins in one step, the box stretched 4 steps of
            // 0.75 to 1.25 margins ahead: 4 margins too big near where the body stops.
            const double stretch = 0.75 + 0.5 * u(rng);
            const Vec2 moved_to = at + 2 * edge;
            REQUIRE(bp.move(proxy, moved_to - Vec2(r, r), moved_to + Vec2(r, r), stretch * edge));
            sweep(proxy, moved_to + (stretch - 1) * 4 * edge, edge / skin);
            REQUIRE(bp.move(proxy, at - Vec2(r, r), at + Vec2(r, r), Vec2(0, 0)));  // back, unstretched
        }
    }
    CHECK(differ == 0);
    CHECK(left > 300000);
    CHECK(stayed > 300000);
}

TEST_CASE("leavingCircles after renumberParticles: each particle's stay box goes with it")
{
    // Two bodies 3 margins apart, renumbered (World::reorderAlongCurve); the one now first moves
    // onto the other's old place: it left its own fat box, though its centre lies in the other's
    // stay box. Read through the other's stay box, the fast path would answer "stays".
    const double skin = 1e-3, r = 3e-3;
    Box2dBroadphase bp(skin);
    const Vec2 a(0.1, 0.1), b = a + Vec2(3 * skin, 0), rr(r, r);
    const int proxy_a = bp.add(0, a - rr, a + rr), proxy_b = bp.add(1, b - rr, b + rr);
    const std::vector<int> proxy = {proxy_b, proxy_a};  // b is particle 0 now, a particle 1
    bp.renumberParticles(proxy);
    const std::vector<Vec2> centre = {a, a}, still = {Vec2::Zero(), Vec2::Zero()};
    const std::vector<double> radius = {r, r};
    std::vector<uint8_t> moved = {2, 2};
    REQUIRE(bp.leaves(proxy_b, a - rr, a + rr, Vec2::Zero()));
    REQUIRE_FALSE(bp.leaves(proxy_a, a - rr, a + rr, Vec2::Zero()));
    CHECK(bp.leavingCircles(0, 2, proxy.data(), centre.data(), radius.data(), still.data(), 1.0, moved.data()));
    CHECK(moved[0] == 1);
    CHECK(moved[1] == 0);
}

TEST_CASE("leavingBoxes: an outline's box, changing its size as it turns, still Box2D's answer")
{
    // A world with polygons boxes each particle by its outline: the box's corners move apart and
    // together as it turns, so each corner has its own stay box. Random walks of both corners (the
    // size too), fast moves now and then, near the origin and 150 m from it; then each corner
    // alone swept across every edge of its stay, in steps of a thousandth of a float spacing.
    for (const double offset : {0.0, 150.0}) {
        CAPTURE(offset);
        const double skin = 1e-3, r = 3e-3;
        Box2dBroadphase bp(skin);
        bp.clear(true);
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const int n = 20;
        std::vector<int> proxies(n);
        std::vector<BodyBox> boxes(n);
        std::vector<Vec2> moves(n);
        std::vector<uint8_t> flags(n, 2);
        int differ = 0, reinserted = 0, kept = 0;
        for (int body = 0; body < n; ++body) {
            const size_t b = size_t(body);
            Vec2 c(offset + 0.01 * body, offset + 0.2), half(r, 0.5 * r);
            boxes[b] = BodyBox{c.x() - half.x(), c.y() - half.y(), c.x() + half.x(), c.y() + half.y()};
            const int proxy = proxies[b] = bp.add(body, boxes[b].lo(), boxes[b].hi());
            for (int k = 0; k < 400; ++k) {
                const double scale = k % 50 == 0 ? 20 * skin : (k % 7 == 0 ? 2 * skin : 0.2 * skin);
                const Vec2 d(scale * u(rng), scale * u(rng));
                c += d;
                half = (half + 0.3 * skin * Vec2(u(rng), u(rng))).cwiseMax(0.2 * r).cwiseMin(2 * r);
                boxes[b] = BodyBox{c.x() - half.x(), c.y() - half.y(), c.x() + half.x(), c.y() + half.y()};
                moves[b] = d, flags[b] = 2;
                const bool any = bp.leavingBoxes(b, b + 1, proxies.data(), boxes.data(), moves.data(), 1.0, flags.data());
                const bool moved = bp.move(proxy, boxes[b].lo(), boxes[b].hi(), d);
                differ += flags[b] != moved || any != moved;
                (moved ? reinserted : kept) += 1;
            }
        }
        CHECK(differ == 0);
        CHECK(reinserted > 1000);
        CHECK(kept > 1000);
    }
    std::mt19937_64 rng(13);
    int differ = 0, left = 0, stayed = 0;
    for (int start = 0; start < 24; ++start) {
        const SweepPlace place = sweepPlace(rng);
        Box2dBroadphase bp(place.skin);
        bp.clear(true);
        const double skin = place.skin, r = place.r, spacing = place.spacing(bp);
        const Vec2 at = place.at, rr(r, r), still(0, 0);
        int proxy = bp.add(0, at - rr, at + rr);
        // Each corner alone, on either axis, across T's edge (1 margin out) and across the huge
        // box's (4 margins in: T then 5 margins beyond the corner), the other corner where it was.
        for (int corner = 0; corner < 2; ++corner)
            for (const Vec2& axis : {Vec2(1, 0), Vec2(0, 1)})
                for (const double edge : {1.0, -4.0}) {
                    const Vec2 out = (corner == 0 ? -1.0 : 1.0) * edge * skin * axis;
                    for (int k = -3000; k <= 3000; k += 3) {
                        const Vec2 shift = out + 1e-3 * spacing * k * axis;
                        BodyBox box{at.x() - r, at.y() - r, at.x() + r, at.y() + r};
                        if (corner == 0) box.lo_x += shift.x(), box.lo_y += shift.y();
                        else box.hi_x += shift.x(), box.hi_y += shift.y();
                        uint8_t moved = 2;
                        bp.leavingBoxes(0, 1, &proxy, &box, &still, 1.0, &moved);
                        const bool exact = bp.leaves(proxy, box.lo(), box.hi(), still);
                        differ += moved != exact;
                        (exact ? left : stayed) += 1;
                    }
                }
    }
    CHECK(differ == 0);
    CHECK(left > 50000);
    CHECK(stayed > 50000);
}
