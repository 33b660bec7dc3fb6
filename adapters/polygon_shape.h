#pragma once
// Convex polygonal particles: their shapes (3 to 8 vertices, Box2D's b2_maxPolygonVertices),
// exact mass properties, and seeded generators. Vertices are in the body frame, counter-clockwise,
// about the centroid, in metres.
#include <vector>

#include "random.h"
#include "vec2.h"

namespace oh {

constexpr int kMaxPolygonVertices = 8;

struct PolygonShape {
    int count = 0;
    Vec2 v[kMaxPolygonVertices];
    double bounding_radius = 0; ///< largest vertex distance from the centroid, m
};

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
