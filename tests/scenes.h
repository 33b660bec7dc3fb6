#pragma once
// Small scenes shared by the tests.
#include <algorithm>
#include <cmath>

#include "packing.h"
#include "polygon_shape.h"
#include "world.h"

namespace oh::test {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double d) { return d * kPi / 180.0; }

/// Hertz + Mindlin spheres without gravity or rolling resistance, the dashpots by `damping`
/// (restitution e).
inline WorldDef spheres(const char* damping = "restitution", double e = 0.5)
{
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.normal = "hertz";
    def.contact.tangential = "mindlin";
    def.contact.rolling = "none";
    def.contact.damping = damping;
    def.contact.restitution = e;
    return def;
}

/// One disc of radius r resting (just touching) on a long floor along x; gravity tilted by theta
/// so that the floor acts as an incline sloping down towards +x.
inline World discOnIncline(WorldDef def, double theta_rad, double r = 4e-3)
{
    def.gravity_m_s2 = 9.81 * Vec2(std::sin(theta_rad), -std::cos(theta_rad));
    Particles p;
    p.addDisc(Vec2(0.0, r), r, def.material.density_kg_m3);
    std::vector<WallDef> walls = {{"floor", Vec2(-1.0, 0.0), Vec2(20.0, 0.0), {}}};
    return World(def, std::move(p), std::move(walls));
}

/// One polygon whose lowest vertex is `lift` above a long floor along x, moving at v; gravity
/// as def gives it.
inline World polygonOverFloor(const WorldDef& def, const PolygonShape& s, double lift = 0.0, const Vec2& v = Vec2::Zero())
{
    double bottom = 0;
    for (int k = 0; k < s.count; ++k) bottom = std::min(bottom, s.v[k].y());
    Particles p;
    p.addPolygon(Vec2(0.0, -bottom + lift), s, def.material.density_kg_m3);
    p.vel[0] = v;
    std::vector<WallDef> walls = {{"floor", Vec2(-1.0, 0.0), Vec2(20.0, 0.0), {}}};
    return World(def, std::move(p), std::move(walls));
}

/// 40 hexagons, each turned at random (seed), on the lattice sites of a 0.06 x 0.12 m box (its
/// walls: boxWalls(0.06, 0.12, false)), 3000 kg/m3: a small bed that falls and settles.
inline Particles hexagonLattice(uint64_t seed)
{
    LatticeFillDef fill;
    fill.x_max_m = 0.06;
    fill.y_max_m = 0.12;
    fill.count = 40;
    const Particles sites = latticeFill(fill, SizeDistributionDef{});
    Particles p;
    Rng rng(seed);
    for (size_t i = 0; i < sites.size(); ++i)
        p.addPolygon(sites.pos[i], regularPolygon(6, sites.radius[i], 2 * kPi * rng.uniform()), 3000);
    return p;
}

} // namespace oh::test
