#pragma once
// Convex polygon against convex polygon in double: Box2D 2.4.1's b2CollidePolygons method
// (separating axes, a reference face, the incident edge clipped to the reference face's sides),
// done here directly on the turned vertices. Before, Box2D found the features in float and they
// were redone in double; the profile (report/speed-log.md) spent more time on that round trip than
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
/// axis (may be null): the pair's hint from its last call, updated. 0: none. 1 + k: a's face k
/// separated them, 1 + kMaxPolygonVertices + k: b's face k; it is tried first, so a pair that
/// stays apart is most often rejected by one face. 1 + 2 kMaxPolygonVertices + k_a +
/// kMaxPolygonVertices k_b: they touched, with a's face k_a and b's face k_b the best; the two
/// searches start there (a touching pair's best faces mostly stay), which saves the search for
/// the face to start from. Any face that separates means no contact, and where a search starts
/// does not change its answer, so the answer is the same with or without a hint.
ManifoldContact collidePolygons(const ConvexOutline& a, const ConvexOutline& b, double tol_m, uint8_t* axis = nullptr);

/// The edge of inc whose normal is most against ref's face `face` (Box2D's incident edge; on a
/// tie the lower index, as a scan in order finds it), walked to from edge `start`: a convex
/// outline's normals turn one way round, so their projections on a direction fall to one lowest
/// and rise again, and each step downhill is a step towards it.
int incidentEdge(const ConvexOutline& ref, int face, const ConvexOutline& inc, int start);

} // namespace oh
