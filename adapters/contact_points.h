#pragma once
// The contact stage as a stream of points. Geometry (the closed-form disc cases and Box2D's
// polygon manifolds alike) emits one row per contact point; one evaluation puts every row
// through the contact law's slots; one scatter adds the forces and torques to the particles in
// the order of the rows. A disc contact is a manifold of one point.
#include <cstdint>
#include <vector>

#include "vec2.h"

namespace oh {

struct ContactPointRow {
    int32_t contact;   ///< index in the particle or the wall contact list
    int32_t first;     ///< the first body: a particle, or -1 for a wall
    int32_t second;    ///< the particle the normal points to
    int32_t wall;      ///< wall index, or -1 for a particle pair
    uint8_t k;         ///< point of the manifold, 0 or 1
    uint8_t count;     ///< points in the manifold, 1 or 2
    uint32_t feature;  ///< Box2D's feature key of the point (0 for discs): carries the spring
    Vec2 normal;       ///< unit, from the first body to the second
    Vec2 point;        ///< m
    double overlap;    ///< m, > 0
    double xi;         ///< tangential spring history of this point, m
    // Filled in by the evaluation:
    Vec2 force = Vec2::Zero(); ///< on the second body, N/m
    double f_n = 0, f_t = 0;
    bool sliding = false;
};

using ContactPointStream = std::vector<ContactPointRow>;

} // namespace oh
