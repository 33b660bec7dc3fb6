#pragma once
// Walls are line segments, static or kinematic. A wall's motion is prescribed: a rotation about
// a pivot by a piecewise-linear angle schedule, plus a constant translation, plus an optional
// rigid motion given as a function of time (a ship's roll, sway and heave, with exact rates); it
// can be removed at a given time (opening a box). Wall velocity enters the contact's relative
// velocity.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "vec2.h"

namespace oh {

/// A rigid motion at one instant: turned by angle about the pivot, the pivot moved by offset.
struct RigidPose {
    double angle_rad = 0, omega_rad_s = 0;
    Vec2 offset_m = Vec2::Zero(), velocity_m_s = Vec2::Zero();
};

struct WallMotionDef {
    Vec2 pivot = Vec2::Zero();            ///< m, in the reference configuration
    std::vector<double> schedule_time_s;  ///< knots of the angle schedule, increasing
    std::vector<double> schedule_angle_rad; ///< counter-clockwise angle at each knot
    Vec2 velocity_m_s = Vec2::Zero();     ///< constant translation
    double removed_at_s = std::numeric_limits<double>::infinity();
    /// Absolute time -> a pose added to the schedule's angle and the translation; empty: none.
    std::function<RigidPose(double)> rigid;
};

struct WallDef {
    std::string name;
    Vec2 p0 = Vec2::Zero(), p1 = Vec2::Zero(); ///< m, reference configuration (t = 0)
    WallMotionDef motion;
    /// Index of the wall's material in the world's list (material.h: 1, the default wall).
    uint8_t material = 1;
};

/// Where a wall is and how it moves at one instant.
struct WallState {
    Vec2 a, b;             ///< current end points, m
    Vec2 pivot;            ///< current pivot, m
    Vec2 velocity;         ///< translation of the pivot, m/s
    double omega = 0;      ///< rad/s about the pivot
    bool active = true;

    /// Velocity of the wall's material point at x, m/s.
    Vec2 velocityAt(const Vec2& x) const { return velocity + crossZ(omega, x - pivot); }
};

WallState wallStateAt(const WallDef& wall, double t_s);

/// The material index of each wall.
inline std::vector<uint8_t> wallMaterials(const std::vector<WallDef>& walls)
{
    std::vector<uint8_t> out;
    for (const WallDef& w : walls) out.push_back(w.material);
    return out;
}

/// Four walls named bottom, left, right, top of a box [0, width] x [0, height] (m).
std::vector<WallDef> boxWalls(double width_m, double height_m, bool with_top);

} // namespace oh
