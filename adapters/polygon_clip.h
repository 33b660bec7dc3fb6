#pragma once
// Convex polygon against convex polygon in double: Box2D 2.4.1's b2CollidePolygons method
// (separating axes, a reference face, the incident edge clipped to the reference face's sides),
// done here directly on the turned vertices. Before, Box2D found the features in float and they
// were redone in double; the profile (README "Speed") spent more time on that round trip than
// on the collision itself.
#include "polygon_contact.h"

namespace oh {

/// A convex, counter-clockwise outline, by coordinate (structure of arrays, so that two
/// vertices or faces are read and projected at once): vertex k at (x[k], y[k]) (m), the unit
/// outward normal (nx[k], ny[k]) of the edge from vertex k to k + 1, its offset plane[k] =
/// n[k].v[k] (m), and the centroid (any point well inside).
struct ConvexOutline {
    int count = 0;
    const double *x = nullptr, *y = nullptr;
    const double *nx = nullptr, *ny = nullptr;
    const double* plane = nullptr;
    Vec2 centre = Vec2::Zero();
    double inradius = 0; ///< m, from the centre to the nearest face (0 is allowed: a weaker bound)
    Vec2 v(int k) const { return Vec2(x[k], y[k]); }
    Vec2 n(int k) const { return Vec2(nx[k], ny[k]); }
};

/// The contact of a and b in their frame: normal from a to b, overlaps and the middles of the
/// overlap, and Box2D's feature keys (the same keys, so a tangential spring keeps its point).
/// tol_m: how much deeper b's best axis must be before its face is taken as the reference
/// (Box2D's 0.1 linear slop), so that the reference does not flip between near ties.
/// axis (may be null): the pair's last separating face, 0 for none, 1 + k for a's face k, 1 +
/// kMaxPolygonVertices + k for b's. It is tried first and updated: a pair that stays apart is
/// then most often rejected by one face. Any face that separates means no contact, so the answer
/// is the same with or without it.
ManifoldContact collidePolygons(const ConvexOutline& a, const ConvexOutline& b, double tol_m, uint8_t* axis = nullptr);

} // namespace oh
