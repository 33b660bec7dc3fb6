#include "particles.h"

#include <cmath>

#include "material.h"

namespace oh {

void Particles::addDisc(const Vec2& centre, double radius_m, double density_kg_m3, Body body)
{
    const bool sphere = body == Body::sphere;
    const double m = density_kg_m3 * M_PI * radius_m * radius_m * (sphere ? 4.0 / 3.0 * radius_m : 1.0);
    pos.push_back(centre);
    vel.push_back(Vec2::Zero());
    force.push_back(Vec2::Zero());
    angle.push_back(0.0);
    omega.push_back(0.0);
    torque.push_back(0.0);
    radius.push_back(radius_m);
    mass.push_back(m);
    inertia.push_back((sphere ? 0.4 : 0.5) * m * radius_m * radius_m);
    locked.push_back(0);
    contact_count.push_back(0);
    shape.push_back(-1);
    material.push_back(kDefaultParticleMaterial);
}

void Particles::addPolygon(const Vec2& centre, const PolygonShape& s, double density_kg_m3, double angle_rad)
{
    std::vector<Vec2> v(s.v, s.v + s.count);
    const PolygonMass pm = polygonMass(v);
    addDisc(centre, s.bounding_radius, density_kg_m3);
    mass.back() = density_kg_m3 * pm.area;
    inertia.back() = density_kg_m3 * pm.polar;
    angle.back() = angle_rad;
    shape.back() = int32_t(shapes.size());
    shapes.push_back(s);
}

void Particles::appendFrom(const Particles& q, size_t i)
{
    pos.push_back(q.pos[i]), vel.push_back(q.vel[i]), force.push_back(q.force[i]);
    angle.push_back(q.angle[i]), omega.push_back(q.omega[i]), torque.push_back(q.torque[i]);
    radius.push_back(q.radius[i]), mass.push_back(q.mass[i]), inertia.push_back(q.inertia[i]);
    locked.push_back(q.locked[i]), contact_count.push_back(q.contact_count[i]);
    material.push_back(q.material[i]);
    shape.push_back(q.isDisc(i) ? -1 : int32_t(shapes.size()));
    if (!q.isDisc(i)) shapes.push_back(q.shapes[q.shape[i]]);
}

Vec2 Particles::vertex(size_t i, int k) const
{
    const double c = std::cos(angle[i]), s = std::sin(angle[i]);
    const Vec2& v = shapes[shape[i]].v[k];
    return pos[i] + Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

} // namespace oh
