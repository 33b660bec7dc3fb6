// The contact stage of World::step as three passes over one stream of contact points
// (contact_points.h): geometry emits the points, the contact law evaluates each one
// (contact_law/contact_point.h), the scatter sums forces and torques per particle in a fixed order.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "contact_geometry.h"
#include "contact_law/contact_point.h"
#include "polygon_contact.h"
#include "world.h"

namespace oh {
namespace {

ManifoldContact onePoint(const ContactPoint& g)
{
    ManifoldContact m;
    m.count = 1;
    m.normal = g.normal;
    m.overlap[0] = g.overlap;
    m.point[0] = g.point;
    m.feature[0] = 0;
    return m;
}

void apart(Contact& c)
{
    c.touching = c.sliding = false;
    c.xi[0] = c.xi[1] = c.theta_r = c.f_n = c.f_t = 0.0;
    c.points = 0;
}

} // namespace

void World::contactForces()
{
    for (size_t i = 0; i < p_.size(); ++i) {
        p_.force[i] = p_.mass[i] * gravity_;
        p_.torque[i] = 0.0;
        p_.contact_count[i] = 0;
    }
    points_.clear();
    emitContactPoints();
    evaluateContactPoints();
    scatterContactPoints();
}

void World::emitContactPoints()
{
    for (size_t n = 0; n < contacts_.particle.size(); ++n) {
        Contact& c = contacts_.particle[n];
        ManifoldContact m;
        if (p_.isDisc(c.i) && p_.isDisc(c.j)) {
            ContactPoint g;
            if (discDiscContact(p_.pos[c.i], p_.radius[c.i], p_.pos[c.j], p_.radius[c.j], g)) m = onePoint(g);
        } else {
            m = particleManifold(p_, c.i, c.j, *polygons_);
        }
        if (m.count == 0) { apart(c); continue; }
        emitManifold(c, int32_t(n), m, c.i, -1, c.j);
    }
    for (size_t n = 0; n < contacts_.wall.size(); ++n) {
        Contact& c = contacts_.wall[n];
        const WallState& w = wall_state_[c.j];
        ManifoldContact m;
        if (p_.isDisc(c.i)) {
            ContactPoint g;
            if (segmentDiscContact(w.a, w.b, p_.pos[c.i], p_.radius[c.i], g)) m = onePoint(g);
        } else {
            m = segmentPolygonManifold(w.a, w.b, p_, c.i, *polygons_);
        }
        if (m.count == 0) { apart(c); continue; }
        emitManifold(c, int32_t(n), m, -1, c.j, c.i);
    }
}

void World::emitManifold(const Contact& c, int32_t index, const ManifoldContact& m, int first, int wall, int second)
{
    const double r_min = first >= 0 ? std::min(p_.radius[first], p_.radius[second]) : p_.radius[second];
    for (int k = 0; k < m.count; ++k) {
        if (m.overlap[k] > max_overlap_fraction_ * r_min)
            first >= 0 ? overlapBlowUp(first, m.overlap[k], r_min, second, -1) : overlapBlowUp(second, m.overlap[k], r_min, -1, wall);
        ContactPointRow row;
        row.contact = index;
        row.first = first;
        row.second = second;
        row.wall = wall;
        row.k = uint8_t(k);
        row.count = uint8_t(m.count);
        row.feature = m.feature[k];
        row.normal = m.normal;
        row.point = m.point[k];
        row.overlap = m.overlap[k];
        // A spring follows its feature from step to step; a new feature starts unloaded.
        row.xi = 0.0;
        for (int q = 0; q < c.points; ++q)
            if (c.feature[q] == m.feature[k]) row.xi = c.xi[q];
        points_.push_back(row);
    }
}

void World::evaluateContactPoints()
{
    for (ContactPointRow& r : points_) {
        const bool wall = r.wall >= 0;
        const Contact& c = wall ? contacts_.wall[r.contact] : contacts_.particle[r.contact];
        // Each point of a two-point manifold carries half the pair's springs and dashpots, so a
        // face contact is as stiff as a disc's at the same overlap.
        const double share = r.count == 1 ? 1.0 : 0.5;
        const double k_n = share * (wall ? law_.k_n_pw : law_.k_n_pp);
        const PointParams params{k_n, share * c.c_n, law_.friction,
                                 {law_.kappa * k_n, share * c.c_t, wall ? law_.mu_pw : law_.mu_pp, law_.reset}};
        const int j = r.second;
        const Vec2 v_first = wall ? wall_state_[r.wall].velocityAt(r.point)
                                  : Vec2(p_.vel[r.first] + crossZ(p_.omega[r.first], r.point - p_.pos[r.first]));
        const Vec2 v_rel = p_.vel[j] + crossZ(p_.omega[j], r.point - p_.pos[j]) - v_first;
        const PointMotion motion{r.overlap, -v_rel.dot(r.normal), v_rel.dot(perp(r.normal))};
        const PointForce f = evaluatePoint(params, motion, dt_, r.xi);
        r.f_n = f.f_n;
        r.f_t = f.f_t;
        r.sliding = f.sliding;
        r.force = f.f_n * r.normal + f.f_t * perp(r.normal);
    }
}

void World::scatterContactPoints()
{
    Vec2 centre = Vec2::Zero();
    for (const ContactPointRow& r : points_) {
        const bool wall = r.wall >= 0;
        Contact& c = wall ? contacts_.wall[r.contact] : contacts_.particle[r.contact];
        const int i = r.first, j = r.second;
        p_.force[j] += r.force;
        p_.torque[j] += cross(r.point - p_.pos[j], r.force);
        if (!wall) {
            p_.force[i] -= r.force;
            p_.torque[i] -= cross(r.point - p_.pos[i], r.force);
        }
        if (r.k == 0) {
            c.f_n = c.f_t = 0.0;
            c.sliding = false;
            centre = Vec2::Zero();
            ++p_.contact_count[j];
            if (!wall) ++p_.contact_count[i];
        }
        c.f_n += r.f_n;
        c.f_t += r.f_t;
        c.sliding |= r.sliding;
        centre += r.f_n * r.point;
        c.xi[r.k] = r.xi;
        c.feature[r.k] = r.feature;
        if (r.k + 1 < r.count) continue;
        // The manifold's last point: the contact's resultant, then its rolling resistance.
        c.points = r.count;
        c.normal = r.normal;
        c.point = r.count > 1 && c.f_n > 0 ? Vec2(centre / c.f_n) : r.point;
        c.touching = true;
        if (p_.isDisc(j) && (wall || p_.isDisc(i))) applyRollingResistance(c, i, j, wall ? wall_state_[r.wall].omega : 0.0);
    }
}

void World::applyRollingResistance(Contact& c, int i, int j, double wall_omega)
{
    if (law_.rolling != RollingModel::constant_torque && law_.rolling != RollingModel::epsd) return;
    const bool wall = i < 0;
    const auto aboutContact = [&](int q) { return p_.inertia[q] + p_.mass[q] * p_.radius[q] * p_.radius[q]; };
    const double r_r = rollingRadius(p_.radius[j], wall ? INFINITY : p_.radius[i]);
    const double i_r = rollingInertia(aboutContact(j), wall ? INFINITY : aboutContact(i));
    const RollingContactParams rp = rollingContactParams(law_.rolling, wall ? law_.k_n_pw : law_.k_n_pp, law_.mu_r,
                                                         law_.eta_r, law_.f_r, r_r, i_r, c.f_n);
    // rollingContactTorque gives the torque on the first body for omega_first - omega_second.
    const double omega_first = wall ? wall_omega : p_.omega[i];
    const double m_first = rollingContactTorque(law_.rolling, rp, omega_first - p_.omega[j], dt_, c.theta_r);
    p_.torque[j] -= m_first;
    if (!wall) p_.torque[i] += m_first;
}

} // namespace oh
