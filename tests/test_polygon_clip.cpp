// collidePolygons (adapters/polygon_clip.h), the polygon-polygon contact in double, against
// closed forms: squares face on face (two points), a corner into a face (one point, either body's
// face the reference), touching, apart; feature keys kept while the pair slides. The speed-ups (the
// cached separating face, a touching pair's start faces, the inradius bound, the walk to the
// incident edge) must never change an answer.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "contact_list.h"
#include "polygon_clip.h"

using namespace oh;

namespace {

constexpr double kSide = 0.01;  // m

/// An outline's coordinates as the poses hold them (by coordinate), with each face's offset
/// n[k].v[k].
struct Coordinates {
    int count = 0;
    double x[kMaxPolygonVertices], y[kMaxPolygonVertices], nx[kMaxPolygonVertices], ny[kMaxPolygonVertices];
    double plane[kMaxPolygonVertices];
    Coordinates(int count_, const Vec2* v, const Vec2* n) : count(count_)
    {
        for (int k = 0; k < count; ++k) {
            x[k] = v[k].x(), y[k] = v[k].y(), nx[k] = n[k].x(), ny[k] = n[k].y();
            plane[k] = n[k].dot(v[k]);
        }
    }
    ConvexOutline outline(const Vec2& centre, double inradius = 0) const { return {count, x, y, nx, ny, plane, centre, inradius}; }
};

/// A square of side kSide centred at `centre`, turned by `angle`: vertices and face normals.
struct Square {
    Vec2 v[4], n[4], c;
    Coordinates soa{0, nullptr, nullptr};
    Square(const Vec2& centre, double angle) : c(centre)
    {
        const double h = 0.5 * kSide, c = std::cos(angle), s = std::sin(angle);
        const Vec2 body[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
        for (int k = 0; k < 4; ++k) v[k] = centre + Vec2(c * body[k].x() - s * body[k].y(), s * body[k].x() + c * body[k].y());
        for (int k = 0; k < 4; ++k) {
            const Vec2 e = v[(k + 1) % 4] - v[k];
            n[k] = Vec2(e.y(), -e.x()).normalized();
        }
        soa = Coordinates(4, v, n);
    }
    ConvexOutline outline() const { return soa.outline(c); }
};

constexpr double kTol = 1e-6;  // m: the reference face's hysteresis, much below the overlaps here
// Positions and overlaps are checked to 1e-15 m: rounding at 1e-2 m is about 1e-18 m.

} // namespace

TEST_CASE("collidePolygons: squares face on face, offset sideways: two points at the overlap's middle")
{
    const double d = 2e-4, e = 3e-3;  // overlap and sideways offset, m
    const Square a(Vec2(0, 0), 0.0), b(Vec2(kSide - d, e), 0.0);
    const ManifoldContact m = collidePolygons(a.outline(), b.outline(), kTol);
    REQUIRE(m.count == 2);
    CHECK((m.normal - Vec2(1, 0)).norm() < 1e-15);
    // The face overlap runs from b's lower corner (y = e - side/2) to a's upper one (side/2).
    const double y_lo = e - 0.5 * kSide, y_hi = 0.5 * kSide;
    const double y0 = std::min(m.point[0].y(), m.point[1].y()), y1 = std::max(m.point[0].y(), m.point[1].y());
    CHECK(std::abs(y0 - y_lo) < 1e-15);
    CHECK(std::abs(y1 - y_hi) < 1e-15);
    for (int k = 0; k < 2; ++k) {
        CHECK(std::abs(m.overlap[k] - d) < 1e-15);
        CHECK(std::abs(m.point[k].x() - (0.5 * kSide - 0.5 * d)) < 1e-15);
    }
    CHECK(m.feature[0] != m.feature[1]);
}

TEST_CASE("collidePolygons: a corner into a face gives one point, with either body's face the reference")
{
    const double d = 1e-4, half_diagonal = kSide / std::sqrt(2.0);
    // b's corner pokes into a's right face: a's face is the reference.
    const Square a(Vec2(0, 0), 0.0), b(Vec2(0.5 * kSide + half_diagonal - d, 1e-3), M_PI / 4);
    const ManifoldContact m = collidePolygons(a.outline(), b.outline(), kTol);
    REQUIRE(m.count == 1);
    CHECK((m.normal - Vec2(1, 0)).norm() < 1e-15);
    CHECK(std::abs(m.overlap[0] - d) < 1e-15);
    CHECK((m.point[0] - Vec2(0.5 * kSide - 0.5 * d, 1e-3)).norm() < 1e-15);
    // a's corner into b's left face: b's face is the reference, the normal still from a to b.
    const Square c(Vec2(0, 1e-3), M_PI / 4), f(Vec2(half_diagonal + 0.5 * kSide - d, 0), 0.0);
    const ManifoldContact g = collidePolygons(c.outline(), f.outline(), kTol);
    REQUIRE(g.count == 1);
    CHECK((g.normal - Vec2(1, 0)).norm() < 1e-15);
    CHECK(std::abs(g.overlap[0] - d) < 1e-15);
    CHECK((g.point[0] - Vec2(half_diagonal - 0.5 * d, 1e-3)).norm() < 1e-15);
    // The order of the bodies turns the normal round and keeps the rest.
    const ManifoldContact h = collidePolygons(f.outline(), c.outline(), kTol);
    REQUIRE(h.count == 1);
    CHECK((h.normal + g.normal).norm() < 1e-15);
    CHECK(std::abs(h.overlap[0] - g.overlap[0]) < 1e-15);
}

TEST_CASE("collidePolygons: touching faces give zero overlap, a gap gives no contact")
{
    const Square a(Vec2(0, 0), 0.0);
    const ManifoldContact touching = collidePolygons(a.outline(), Square(Vec2(kSide, 0), 0.0).outline(), kTol);
    REQUIRE(touching.count == 2);
    CHECK(std::abs(touching.overlap[0]) < 1e-15);
    CHECK(std::abs(touching.overlap[1]) < 1e-15);
    CHECK(collidePolygons(a.outline(), Square(Vec2(kSide + 1e-6, 0), 0.0).outline(), kTol).count == 0);
    // A corner towards a corner, inside each other's bounding circles (centres 1.34e-2 m apart,
    // radii 7.07e-3 m) but 1.4e-3 m apart across b's face.
    CHECK(collidePolygons(a.outline(), Square(Vec2(0.95 * kSide, 0.95 * kSide), M_PI / 4).outline(), kTol).count == 0);
}

TEST_CASE("collidePolygons: the feature keys stay while the pair slides along the face")
{
    const Square a(Vec2(0, 0), 0.0);
    const ManifoldContact m0 = collidePolygons(a.outline(), Square(Vec2(kSide - 2e-4, 3e-3), 0.0).outline(), kTol);
    const ManifoldContact m1 = collidePolygons(a.outline(), Square(Vec2(kSide - 2e-4, 3.1e-3), 0.0).outline(), kTol);
    REQUIRE(m0.count == 2);
    REQUIRE(m1.count == 2);
    for (int k = 0; k < 2; ++k) CHECK(m0.feature[k] == m1.feature[k]);
}

TEST_CASE("compactFeature: every feature key of polygons up to 8 vertices has a byte of its own")
{
    // A contact keeps its points' features as bytes (Contact::feature): two keys sharing one
    // would carry a spring over to another point.
    std::vector<int> seen(256, 0);
    for (uint32_t ia = 0; ia < 8; ++ia)
        for (uint32_t ib = 0; ib < 8; ++ib)
            for (uint32_t ta = 0; ta < 2; ++ta)
                for (uint32_t tb = 0; tb < 2; ++tb) ++seen[compactFeature(ia | ib << 8 | ta << 16 | tb << 24)];
    CHECK(std::count(seen.begin(), seen.end(), 1) == 256);
    CHECK(compactFeature(0) == 0);  // a disc's point, and Box2D's circle manifolds
}

namespace {

/// A w x h rectangle centred at `centre`, turned by `angle` (long thin ones make the centroid a
/// poor guide to the best face, which is where a wrong bound would show).
struct Rect {
    Vec2 v[4], n[4], c;
    double inradius;
    Coordinates soa{0, nullptr, nullptr};
    Rect(const Vec2& centre, double w, double h, double angle) : c(centre), inradius(0.5 * std::min(w, h))
    {
        const double co = std::cos(angle), s = std::sin(angle);
        const Vec2 body[4] = {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}};
        for (int k = 0; k < 4; ++k) v[k] = centre + Vec2(co * body[k].x() - s * body[k].y(), s * body[k].x() + co * body[k].y());
        for (int k = 0; k < 4; ++k) {
            const Vec2 e = v[(k + 1) % 4] - v[k];
            n[k] = Vec2(e.y(), -e.x()).normalized();
        }
        soa = Coordinates(4, v, n);
    }
    ConvexOutline outline(bool bound) const { return soa.outline(c, bound ? inradius : 0.0); }
};

bool sameManifold(const ManifoldContact& a, const ManifoldContact& b)
{
    if (a.count != b.count || (a.count > 0 && a.normal != b.normal)) return false;
    for (int k = 0; k < a.count; ++k)
        if (a.overlap[k] != b.overlap[k] || a.point[k] != b.point[k] || a.feature[k] != b.feature[k]) return false;
    return true;
}

} // namespace

TEST_CASE("collidePolygons: the cached separating face, the start faces and the inradius bound change no answer")
{
    // Random rectangle pairs (aspect 1 to 4) from deep overlap to well apart, every angle; each
    // answer compared bit for bit with the plain search (no cache, no inradius).
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int touching = 0, apart = 0, cached_rejections = 0;
    for (int k = 0; k < 4000; ++k) {
        const double wa = kSide * (1 + 3 * u(rng)), wb = kSide * (1 + 3 * u(rng));
        const double dist = (0.5 + 0.25 * (wa + wb) / kSide) * kSide * (0.6 + 0.8 * u(rng)), dir = 2 * M_PI * u(rng);
        const Rect a(Vec2(0, 0), wa, kSide, 2 * M_PI * u(rng)), b(Vec2(dist * std::cos(dir), dist * std::sin(dir)), wb, kSide, 2 * M_PI * u(rng));
        const ManifoldContact plain = collidePolygons(a.outline(false), b.outline(false), kTol);
        const ManifoldContact bounded = collidePolygons(a.outline(true), b.outline(true), kTol);
        CHECK(sameManifold(plain, bounded));
        // Every cache value, stale or nonsense, gives the plain answer: none, a separating face
        // (1 to 16), a touching pair's two start faces (17 to 80), and out of range. A face that
        // separates is kept, and a pair that touches keeps its faces.
        for (int axis = 0; axis <= 81; axis += 1) {
            uint8_t cache = uint8_t(axis == 81 ? 255 : axis);
            const ManifoldContact m = collidePolygons(a.outline(true), b.outline(true), kTol, &cache);
            if (!sameManifold(plain, m)) FAIL_CHECK("pair ", k, " cache ", axis);
            CHECK((cache >= 1 && cache <= 2 * kMaxPolygonVertices) == (plain.count == 0));
            CHECK((cache > 2 * kMaxPolygonVertices) == (plain.count > 0));
        }
        (plain.count > 0 ? touching : apart) += 1;
        uint8_t cache = 0;
        collidePolygons(a.outline(true), b.outline(true), kTol, &cache);
        if (cache != 0 && collidePolygons(a.outline(true), b.outline(true), kTol, &cache).count == 0) ++cached_rejections;
    }
    CHECK(touching > 1000);
    CHECK(apart > 1000);
    CHECK(cached_rejections == apart);
}

TEST_CASE("collidePolygons: a short edge beside the face, nearly collinear with a long one, does not hide the overlap")
{
    // b's underside: a long edge under a's top face, tilted down by delta over its 9 mm, then a
    // short level edge beside a. The short one is the most antiparallel to a's face (Box2D's
    // incident edge) and clips to nothing; the overlap d must still give the long edge's points.
    const double d = 2e-4, delta = 5e-7, h = 0.5 * kSide, top = h;
    const Square a(Vec2(0, 0), 0.0);
    const Vec2 v[5] = {{-3e-3, top - d}, {6e-3, top - d - delta}, {7e-3, top - d - delta}, {7e-3, 12e-3}, {-3e-3, 12e-3}};
    Vec2 n[5];
    for (int k = 0; k < 5; ++k) {
        const Vec2 e = v[(k + 1) % 5] - v[k];
        n[k] = Vec2(e.y(), -e.x()).normalized();
    }
    const Coordinates b5(5, v, n);
    const ConvexOutline b = b5.outline(Vec2(2e-3, 8e-3));
    const ManifoldContact m = collidePolygons(a.outline(), b, kTol);  // delta < kTol: a's face is the reference
    REQUIRE(m.count == 2);
    CHECK((m.normal - Vec2(0, 1)).norm() < 1e-15);
    const int left = m.point[0].x() < m.point[1].x() ? 0 : 1, right = 1 - left;
    CHECK(std::abs(m.overlap[left] - d) < 1e-15);
    CHECK(std::abs(m.overlap[right] - (d + delta * 8.0 / 9.0)) < 1e-15);
    CHECK((m.point[left] - Vec2(-3e-3, top - 0.5 * d)).norm() < 1e-15);
    CHECK((m.point[right] - Vec2(h, top - 0.5 * m.overlap[right])).norm() < 1e-15);
}

namespace {

/// Box2D's incident edge by a scan in order: the first edge of inc whose normal is most against
/// ref's face `face`.
int scannedIncidentEdge(const ConvexOutline& ref, int face, const ConvexOutline& inc)
{
    int best = 0;
    for (int i = 1; i < inc.count; ++i)
        if (ref.n(face).dot(inc.n(i)) < ref.n(face).dot(inc.n(best))) best = i;
    return best;
}

/// A random convex outline of `count` vertices on a circle of radius kSide (sorted angles).
Coordinates randomConvex(std::mt19937_64& rng, int count)
{
    std::uniform_real_distribution<double> u(0.0, 2 * M_PI);
    double angle[kMaxPolygonVertices];
    for (int k = 0; k < count; ++k) angle[k] = u(rng);
    std::sort(angle, angle + count);
    Vec2 v[kMaxPolygonVertices], n[kMaxPolygonVertices];
    for (int k = 0; k < count; ++k) v[k] = kSide * Vec2(std::cos(angle[k]), std::sin(angle[k]));
    for (int k = 0; k < count; ++k) {
        const Vec2 e = v[(k + 1) % count] - v[k];
        n[k] = Vec2(e.y(), -e.x()).normalized();
    }
    return Coordinates(count, v, n);
}

} // namespace

TEST_CASE("incidentEdge: walked to from any start, it is the scan's edge, a tie going to the lower index")
{
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> count(3, kMaxPolygonVertices);
    for (int k = 0; k < 2000; ++k) {
        const Coordinates ref = randomConvex(rng, count(rng)), inc = randomConvex(rng, count(rng));
        for (int face = 0; face < ref.count; ++face)
            for (int start = 0; start < inc.count; ++start)
                if (incidentEdge(ref.outline(Vec2::Zero()), face, inc.outline(Vec2::Zero()), start) !=
                    scannedIncidentEdge(ref.outline(Vec2::Zero()), face, inc.outline(Vec2::Zero())))
                    FAIL_CHECK("pair ", k, " face ", face, " start ", start);
    }
    // Exact ties: a square at 0 deg against one at 45 deg (normals of equal components), each of
    // whose faces has two edges equally against it, one pair across the wrap (3 and 0).
    const double s = std::sqrt(0.5);
    const Vec2 v[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}};  // unused by the walk
    const Vec2 n_axes[4] = {{0, -1}, {1, 0}, {0, 1}, {-1, 0}}, n_diagonal[4] = {{s, -s}, {s, s}, {-s, s}, {-s, -s}};
    const Coordinates axes(4, v, n_axes), diagonal(4, v, n_diagonal);
    const int expected[4] = {1, 2, 0, 0};  // per face of `axes`: (0, -1) meets 1 and 2 ... (-1, 0) meets 0 and 1
    for (int face = 0; face < 4; ++face)
        for (int start = 0; start < 4; ++start) {
            CHECK(scannedIncidentEdge(axes.outline(Vec2::Zero()), face, diagonal.outline(Vec2::Zero())) == expected[face]);
            CHECK(incidentEdge(axes.outline(Vec2::Zero()), face, diagonal.outline(Vec2::Zero()), start) == expected[face]);
        }
}
