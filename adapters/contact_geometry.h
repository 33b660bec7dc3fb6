#pragma once
// Contact geometry of discs and segments in double precision, from the positions the adapter owns.
// Box2D's b2CollideCircles / b2CollideEdgeAndCircle give the same answer in float, which 400 mm
// from the origin spoils a 1e-4 mm overlap by ~8 %, so for discs the closed forms are used here and
// Box2D is kept for what it is good at: finding candidate pairs (box2d_broadphase.h).
#include "vec2.h"

namespace oh {

struct ContactPoint {
    Vec2 normal;    ///< unit, from body i (or the wall) towards body j (or the disc)
    double overlap; ///< m, > 0 when touching
    Vec2 point;     ///< m, the middle of the overlap
};

/// Disc i at ci (radius ri) against disc j at cj. False when apart, and when a position is not
/// finite: a particle gone bad must not hand its NaN to its neighbours, or the blow-up report
/// would name one of them instead of it.
inline bool discDiscContact(const Vec2& ci, double ri, const Vec2& cj, double rj, ContactPoint& out)
{
    const Vec2 d = cj - ci;
    const double dist2 = d.squaredNorm();
    const double rsum = ri + rj;
    if (!(dist2 < rsum * rsum)) return false;
    const double dist = std::sqrt(dist2);
    out.normal = dist > 0 ? Vec2(d / dist) : Vec2(1, 0);
    out.overlap = rsum - dist;
    out.point = ci + out.normal * (ri - 0.5 * out.overlap);
    return true;
}

/// Segment [a, b] against the disc at c (radius r). The normal points from the nearest point of
/// the segment (an end point included) to the centre. False when apart.
inline bool segmentDiscContact(const Vec2& a, const Vec2& b, const Vec2& c, double r, ContactPoint& out)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    double s = len2 > 0 ? (c - a).dot(ab) / len2 : 0.0;
    s = s < 0 ? 0 : (s > 1 ? 1 : s);
    const Vec2 q = a + s * ab;
    const Vec2 d = c - q;
    const double dist2 = d.squaredNorm();
    if (dist2 >= r * r) return false;
    const double dist = std::sqrt(dist2);
    out.normal = dist > 0 ? Vec2(d / dist) : perp(ab).normalized();
    out.overlap = r - dist;
    out.point = q - out.normal * (0.5 * out.overlap);  // the overlap spans [q - n overlap, q]
    return true;
}

} // namespace oh
