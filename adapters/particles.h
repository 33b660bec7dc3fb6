#pragma once
// Particle state as plain arrays (structure of arrays), double precision, SI units per metre of
// thickness: a disc is a cylinder 1 m long, so mass is kg/m and inertia kg m^2/m. With the sphere
// body (Body::sphere) every particle is a sphere moving in the plane: the same arrays then hold kg,
// kg m^2, N and N m (what 3D codes mean by a 2D run).
#include <cstdint>
#include <vector>

#include "polygon_shape.h"
#include "vec2.h"

namespace oh {

/// What a round particle is out of the plane: a cylinder 1 m long (m = rho pi r^2, I = m r^2/2),
/// or a sphere (m = (4/3) rho pi r^3, I = (2/5) m r^2).
enum class Body { disc, sphere };

struct Particles {
    std::vector<Vec2> pos;       ///< centre of mass, m
    std::vector<Vec2> vel;       ///< m/s
    std::vector<Vec2> force;     ///< N/m, summed over the last step's contacts and gravity
    std::vector<double> angle;   ///< rad
    std::vector<double> omega;   ///< rad/s
    std::vector<double> torque;  ///< N m/m that drove the last step (after the rotation cap)
    std::vector<double> radius;  ///< m
    std::vector<double> mass;    ///< kg/m
    std::vector<double> inertia; ///< kg m^2/m about the centre
    std::vector<uint8_t> locked; ///< 1 when the cap held the particle still in the last step
    std::vector<uint16_t> contact_count; ///< touching contacts in the last step
    /// Index into `shapes` for a polygon, -1 for a disc. For a polygon, `radius` is its
    /// bounding radius (broadphase box, time step) and `angle` turns its vertices.
    std::vector<int32_t> shape;
    std::vector<PolygonShape> shapes;
    /// Index of the particle's material in the world's list (material.h: 0, the default).
    std::vector<uint8_t> material;

    bool isDisc(size_t i) const { return shape[i] < 0; }

    size_t size() const { return pos.size(); }
    /// Particle i's kinetic energy, translation and rotation, J/m.
    double kineticEnergy(size_t i) const { return 0.5 * (mass[i] * vel[i].squaredNorm() + inertia[i] * omega[i] * omega[i]); }

    /// Appends a round particle at rest (a disc, or a sphere with Body::sphere). density in kg/m^3.
    void addDisc(const Vec2& centre, double radius_m, double density_kg_m3, Body body = Body::disc);
    /// Appends a polygon at rest with its centroid at `centre`, turned by angle_rad.
    void addPolygon(const Vec2& centre, const PolygonShape& s, double density_kg_m3, double angle_rad = 0);
    /// Appends particle i of q, state and shape.
    void appendFrom(const Particles& q, size_t i);
    /// Vertex k of polygon i in the world frame, m.
    Vec2 vertex(size_t i, int k) const;
};

/// Applies f(p's array, q's array) to every per-particle array (not `shapes`), so that adding,
/// removing and reordering stay in step with the fields of Particles.
template <class F>
void forEachParticleArray(Particles& p, const Particles& q, F&& f)
{
    f(p.pos, q.pos), f(p.vel, q.vel), f(p.force, q.force), f(p.angle, q.angle);
    f(p.omega, q.omega), f(p.torque, q.torque), f(p.radius, q.radius), f(p.mass, q.mass);
    f(p.inertia, q.inertia), f(p.locked, q.locked);
    f(p.contact_count, q.contact_count), f(p.shape, q.shape), f(p.material, q.material);
}

} // namespace oh
