#include "particles.h"

#include <cmath>

namespace oh {

void Particles::addDisc(const Vec2& centre, double radius_m, double density_kg_m3)
{
    const double m = density_kg_m3 * M_PI * radius_m * radius_m;
    pos.push_back(centre);
    vel.push_back(Vec2::Zero());
    force.push_back(Vec2::Zero());
    angle.push_back(0.0);
    omega.push_back(0.0);
    torque.push_back(0.0);
    radius.push_back(radius_m);
    mass.push_back(m);
    inertia.push_back(0.5 * m * radius_m * radius_m);
    m_lim.push_back(0.0);
    locked.push_back(0);
    contact_count.push_back(0);
}

} // namespace oh
