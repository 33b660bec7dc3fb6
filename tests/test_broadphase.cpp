// The broadphase's read-only "does this body leave its fat box" test (World::findPairs runs it on
// all threads) must give Box2D's own MoveProxy decision in every case, or a pair would be missed
// (a reinsertion skipped) or the tree would differ from the one-call-per-body history.
#include <doctest/doctest.h>

#include <random>

#include "box2d_broadphase.h"

using namespace oh;

TEST_CASE("leaves() and leavingCircles() give MoveProxy's decision: still inside, left, and a fat box grown too large")
{
    const double skin = 1e-3, r = 3e-3;
    Box2dBroadphase bp(skin);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> step(-1.0, 1.0);
    int agree = 0, reinserted = 0, kept = 0;
    for (int body = 0; body < 20; ++body) {
        Vec2 c(0.01 * body, 0.2);
        const int proxy = bp.add(body, c - Vec2(r, r), c + Vec2(r, r));
        for (int k = 0; k < 400; ++k) {
            // Small jitter most of the time; now and then a fast move (a displacement that fattens
            // the box along the motion), then stops that let the fat box outgrow the huge box.
            const double scale = k % 50 == 0 ? 20 * skin : (k % 7 == 0 ? 2 * skin : 0.2 * skin);
            const Vec2 d(scale * step(rng), scale * step(rng));
            c += d;
            const Vec2 lo = c - Vec2(r, r), hi = c + Vec2(r, r);
            const bool predicted = bp.leaves(proxy, lo, hi, d);
            // The range form World::findPairs calls, on this one body (displacement 1 s x d).
            uint8_t in_range = 2;
            const bool any = bp.leavingCircles(0, 1, &proxy, &c, &r, &d, 1.0, &in_range);
            if (in_range != predicted || any != predicted) FAIL_CHECK("body ", body, " move ", k, ": leavingCircles differs");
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
