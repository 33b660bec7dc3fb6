#pragma once
// The contact stage as a stream of points. Geometry (the closed-form disc cases and Box2D's
// polygon manifolds alike) emits one row per contact point with its kinematics; one evaluation
// puts every row through the contact law's slots, reading nothing but the row; one scatter adds
// the forces and torques to the particles in the order of the rows. A disc contact is a
// manifold of one point.
#include <cstdint>
#include <vector>

#include "contact_law/contact_point.h"
#include "vec2.h"

namespace oh {

struct ContactPointRow {
    int32_t contact;   ///< index in the particle list, or in the wall list when first < 0
    int32_t first;     ///< the first body: a particle, or -1 for a wall
    int32_t second;    ///< the particle the normal points to
    uint8_t feature;   ///< the point's compactFeature (0 for discs): carries the spring
    uint8_t k;         ///< point of the manifold, 0 or 1
    uint8_t count;     ///< points in the manifold, 1 or 2
    uint8_t split;     ///< the pair's springs and dashpots are split over this many points: 1 (discs, spheres), 2 (polygons)
    uint16_t pair;     ///< the contact's entry in the law's pair table (pp, or pw for a wall)
    bool sliding;      ///< filled in by the evaluation
    Vec2 normal;       ///< unit, from the first body to the second
    Vec2 point;        ///< m
    PointMotion motion;///< overlap and relative velocity at the point
    double root_m;     ///< this point's share of the pair's sqrt(m*): its dashpots are PairLaw's per root m times this
    double xi;         ///< tangential spring history of this point, m (advanced by the evaluation)
    double f_n, f_t;   ///< filled in by the evaluation, N/m
};

using ContactPointStream = std::vector<ContactPointRow>;

} // namespace oh
