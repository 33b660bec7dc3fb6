#pragma once
// Small 2D vector helpers on Eigen, in double precision. Every length is in metres.
#include <Eigen/Core>

namespace oh {

using Vec2 = Eigen::Vector2d;

/// z-component of the 2D cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// omega (about z) x r, for a rotation rate omega in rad/s.
inline Vec2 crossZ(double omega, const Vec2& r) { return Vec2(-omega * r.y(), omega * r.x()); }

/// The normal turned +90 degrees: the tangent direction of a contact.
inline Vec2 perp(const Vec2& n) { return Vec2(-n.y(), n.x()); }

} // namespace oh
