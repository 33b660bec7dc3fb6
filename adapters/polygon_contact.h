#pragma once
// Contact geometry of polygons: polygon pairs in double (polygon_clip.h, Box2D's method) on the
// poses as they stand, a polygon against a disc or a wall from Box2D's manifolds
// (b2CollidePolygonAndCircle, b2CollideEdgeAndPolygon). Box2D's pairs are evaluated in a frame
// local to them (origin at the first body, Box2D length units), so that float keeps its precision
// for the overlap: about 1e-7 of a particle size, not of the distance from the world origin.
// Polygon and edge skins (m_radius) are set to 0: the overlap is the true one.
#include <cstdint>
#include <memory>
#include <vector>

#include "box2d_broadphase.h"
#include "particles.h"

namespace oh {

struct ManifoldContact {
    int count = 0;          ///< 0 (apart), 1 or 2 points
    Vec2 normal;            ///< unit, from the first body (or the wall) to the second
    double overlap[2];      ///< m, per point
    Vec2 point[2];          ///< m, middle of the overlap at each point
    uint32_t feature[2];    ///< Box2D's contact feature key: matches a point from step to step
};

/// The particles' shapes as Box2D polygons in Box2D length units, built once (shapes change only
/// when particles are added, removed or restored) rather than for every pair at every step, and
/// each polygon's pose (its vertices where they stand, face normals and offsets), set once per
/// step by turn().
class Box2dPolygons {
public:
    Box2dPolygons(const Particles& p, double units_per_m);
    ~Box2dPolygons();
    struct Table;
    struct Pose;
    const Table& table() const { return *table_; }
    double unitsPerMetre() const { return scale_; }
    /// Sets the poses of polygons begin to end from their positions and angles, and every
    /// particle's box (boxes()). Call it for every particle after they move and before the
    /// broadphase's test and the manifolds; each call writes only its own entries, so calls on
    /// disjoint ranges may run on several threads. The profile's largest cost was this turning,
    /// redone for every pair: two sines and cosines and all vertices of both bodies.
    void turn(const Particles& p, size_t begin, size_t end);
    /// Whether the axis-aligned boxes of i's and j's outlines as turned overlap: the test that
    /// rejects, before any other, the candidate pairs whose outlines' boxes lie apart within the
    /// tree's margin.
    bool boxesOverlap(int i, int j) const
    {
        const BodyBox& a = boxes_[size_t(i)];
        const BodyBox& b = boxes_[size_t(j)];
        return a.lo_x <= b.hi_x && b.lo_x <= a.hi_x && a.lo_y <= b.hi_y && b.lo_y <= a.hi_y;
    }

    /// Per particle, the bounds of its outline as it stands (turn()), m: a polygon's vertices, a
    /// disc's circle. Empty in a world of discs only.
    const std::vector<BodyBox>& boxes() const { return boxes_; }

private:
    void turnOne(const Particles& p, size_t i, double sin_angle, double cos_angle);
    std::unique_ptr<Table> table_;
    std::vector<BodyBox> boxes_;  ///< per particle, set by turn(); empty in a world of discs only
    double scale_;
};

/// Polygon or disc i against polygon or disc j (at least one a polygon).
ManifoldContact particleManifold(const Particles& p, int i, int j, const Box2dPolygons& polygons, uint8_t* axis = nullptr);

/// The segment [a, b] against polygon j.
ManifoldContact segmentPolygonManifold(const Vec2& a, const Vec2& b, const Particles& p, int j,
                                       const Box2dPolygons& polygons);

} // namespace oh
