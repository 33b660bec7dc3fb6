#pragma once
// Convex polygonal particles: their shapes (3 to 8 vertices, Box2D's b2_maxPolygonVertices),
// exact mass properties, and seeded generators. Vertices are in the body frame, counter-clockwise,
// about the centroid, in metres.
#include <cstdint>
#include <vector>

#include "random.h"
#include "vec2.h"

namespace oh {

constexpr int kMaxPolygonVertices = 8;

/// Every byte set (checkpoints write shapes as bytes, which then depend on the state alone):
/// no padding, and the unused vertices are zero.
struct PolygonShape {
    int32_t count = 0;
    int32_t zero = 0;           ///< where padding would be, held at 0
    double bounding_radius = 0; ///< largest vertex distance from the centroid, m
    Vec2 v[kMaxPolygonVertices];
    PolygonShape()
    {
        for (Vec2& x : v) x.setZero();
    }
};
static_assert(sizeof(PolygonShape) == 16 + sizeof(Vec2) * kMaxPolygonVertices, "PolygonShape has padding");

struct PolygonMass {
    double area = 0;     ///< m^2
    Vec2 centroid;       ///< m, in the frame of the given vertices
    double polar = 0;    ///< second moment of area about the centroid, m^4 (inertia = density x polar)
};

/// Exact area, centroid and polar second moment of a simple counter-clockwise polygon.
PolygonMass polygonMass(const std::vector<Vec2>& v);

/// A regular n-gon with the area of a disc of radius r_equiv, turned by angle_rad.
PolygonShape regularPolygon(int n, double r_equiv, double angle_rad);

/// A random convex polygon of up to n vertices with the area of a disc of radius r_equiv:
/// vertices at random angles on an ellipse of aspect `elongation` (>= 1), radii jittered by
/// `angularity` (0..0.9), convex hull taken, turned at random, centred on its centroid.
PolygonShape irregularPolygon(Rng& rng, int n, double r_equiv, double elongation, double angularity);

/// Re-centres vertices on their centroid, counter-clockwise, and fills bounding_radius.
PolygonShape makeShape(std::vector<Vec2> v);

} // namespace oh
