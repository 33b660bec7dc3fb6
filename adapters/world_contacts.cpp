// The contact stage of World::step: every candidate pair through the contact law's slots,
// normal -> damping -> tangential -> rolling, forces and torques summed per particle. Disc pairs
// take a one-point fast path; polygon pairs go through Box2D's manifolds (polygon_contact.h).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "contact_geometry.h"
#include "contact_law/damping.h"
#include "polygon_contact.h"
#include "world.h"

namespace oh {

void World::contactForces()
{
    for (size_t i = 0; i < p_.size(); ++i) {
        p_.force[i] = p_.mass[i] * gravity_;
        p_.torque[i] = 0.0;
        p_.contact_count[i] = 0;
    }
    const bool contact_rolling = law_.rolling == RollingModel::constant_torque || law_.rolling == RollingModel::epsd;

    // One contact point between body i (a particle, or a wall) and particle j: the relative
    // velocity of j's material point, then normal -> damping -> tangential. `share` splits the
    // pair's stiffness and dashpots over the points of a manifold, so that a face contact is as
    // stiff as a disc's. Returns the force on j.
    struct PointResult {
        Vec2 force;
        double f_n, f_t;
        bool sliding;
    };
    auto pointForce = [&](const Contact& c, double& xi, const Vec2& n, double overlap, const Vec2& point, int j,
                          const Vec2& v_other, double k_n, double mu, double share) {
        const Vec2 t = perp(n);
        const Vec2 v_rel = p_.vel[j] + crossZ(p_.omega[j], point - p_.pos[j]) - v_other;
        const double f_n = voigtNormalForce(normalSpringForce(share * k_n, overlap), share * c.c_n, -v_rel.dot(n));
        TangentialResult ft{0.0, false};
        if (law_.friction)
            ft = tangentialForce({share * law_.kappa * k_n, share * c.c_t, mu, law_.reset}, f_n, v_rel.dot(t), dt_, xi);
        return PointResult{f_n * n + ft.force * t, f_n, ft.force, ft.sliding};
    };
    // Rolling resistance between discs (Ai et al.); returns the torque on j.
    auto rollingTorque = [&](Contact& c, int j, double omega_other, double k_n, double f_n, double r_roll) {
        if (!contact_rolling) return 0.0;
        RollingContactParams rp;
        rp.m_max = law_.mu_r * r_roll * f_n;
        if (law_.rolling == RollingModel::epsd) {
            rp.k_r = 2.25 * k_n * law_.mu_r * law_.mu_r * r_roll * r_roll;
            const double i_r = p_.inertia[j] + p_.mass[j] * p_.radius[j] * p_.radius[j];
            rp.c_r = law_.eta_r * 2.0 * std::sqrt(i_r * rp.k_r);
        }
        return -rollingContactTorque(law_.rolling, rp, omega_other - p_.omega[j], dt_, c.theta_r);
    };
    auto apart = [](Contact& c) {
        c.touching = c.sliding = false;
        c.xi[0] = c.xi[1] = c.theta_r = c.f_n = c.f_t = 0.0;
        c.points = 0;
    };
    // A manifold of one or two points: springs carried over by feature, forces applied at each
    // point, the resultant stored for sensors and output. i < 0: a wall moving with wall_state.
    auto applyManifold = [&](Contact& c, const ManifoldContact& m, int i, const WallState* wall, int j,
                             double k_n, double mu) {
        // Springs follow their feature; a disc contact (one point, feature 0) keeps its own.
        double xi[2] = {0.0, 0.0};
        for (int k = 0; k < m.count; ++k)
            for (int q = 0; q < c.points; ++q)
                if (c.feature[q] == m.feature[k]) xi[k] = c.xi[q];
        const double share = m.count == 1 ? 1.0 : 0.5;
        c.f_n = c.f_t = 0.0;
        c.sliding = false;
        Vec2 centre = Vec2::Zero();
        for (int k = 0; k < m.count; ++k) {
            const Vec2& pt = m.point[k];
            const Vec2 v_other = wall ? wall->velocityAt(pt) : Vec2(p_.vel[i] + crossZ(p_.omega[i], pt - p_.pos[i]));
            const PointResult r = pointForce(c, xi[k], m.normal, m.overlap[k], pt, j, v_other, k_n, mu, share);
            p_.force[j] += r.force;
            p_.torque[j] += cross(pt - p_.pos[j], r.force);
            if (!wall) {
                p_.force[i] -= r.force;
                p_.torque[i] -= cross(pt - p_.pos[i], r.force);
            }
            c.f_n += r.f_n;
            c.f_t += r.f_t;
            c.sliding |= r.sliding;
            if (m.count > 1) centre += r.f_n * pt;
            c.xi[k] = xi[k];
            c.feature[k] = m.feature[k];
        }
        c.points = uint8_t(m.count);
        c.normal = m.normal;
        c.point = m.count > 1 && c.f_n > 0 ? Vec2(centre / c.f_n) : m.point[0];
        c.touching = true;
        ++p_.contact_count[j];
        if (!wall) ++p_.contact_count[i];
    };

    // The disc case of applyManifold: one point, its spring kept as is.
    auto applyPoint = [&](Contact& c, const ContactPoint& g, int i, const WallState* wall, int j, double k_n, double mu) {
        const Vec2 v_other = wall ? wall->velocityAt(g.point) : Vec2(p_.vel[i] + crossZ(p_.omega[i], g.point - p_.pos[i]));
        const PointResult r = pointForce(c, c.xi[0], g.normal, g.overlap, g.point, j, v_other, k_n, mu, 1.0);
        p_.force[j] += r.force;
        p_.torque[j] += cross(g.point - p_.pos[j], r.force);
        if (!wall) {
            p_.force[i] -= r.force;
            p_.torque[i] -= cross(g.point - p_.pos[i], r.force);
            ++p_.contact_count[i];
        }
        ++p_.contact_count[j];
        c.f_n = r.f_n, c.f_t = r.f_t, c.sliding = r.sliding;
        c.normal = g.normal, c.point = g.point;
        c.touching = true;
        c.points = 1;
    };

    for (Contact& c : contacts_.particle) {
        const int i = c.i, j = c.j;
        const double r_min = std::min(p_.radius[i], p_.radius[j]);
        if (p_.isDisc(i) && p_.isDisc(j)) {
            ContactPoint g;
            if (!discDiscContact(p_.pos[i], p_.radius[i], p_.pos[j], p_.radius[j], g)) { apart(c); continue; }
            if (g.overlap > max_overlap_fraction_ * r_min) overlapBlowUp(i, g.overlap, r_min, fmt::format("particle {}", j).c_str());
            applyPoint(c, g, i, nullptr, j, law_.k_n_pp, law_.mu_pp);
            if (contact_rolling) {
                const double m_roll = rollingTorque(c, j, p_.omega[i], law_.k_n_pp, c.f_n, r_min * std::max(p_.radius[i], p_.radius[j]) / (p_.radius[i] + p_.radius[j]));
                p_.torque[j] += m_roll;
                p_.torque[i] -= m_roll;
            }
            continue;
        }
        const ManifoldContact m = particleManifold(p_, i, j, *polygons_);
        if (m.count == 0) { apart(c); continue; }
        for (int k = 0; k < m.count; ++k)
            if (m.overlap[k] > max_overlap_fraction_ * r_min) overlapBlowUp(i, m.overlap[k], r_min, fmt::format("particle {}", j).c_str());
        applyManifold(c, m, i, nullptr, j, law_.k_n_pp, law_.mu_pp);
    }
    for (Contact& c : contacts_.wall) {
        const WallState& w = wall_state_[c.j];
        const int i = c.i;
        if (p_.isDisc(i)) {
            ContactPoint g;
            if (!segmentDiscContact(w.a, w.b, p_.pos[i], p_.radius[i], g)) { apart(c); continue; }
            if (g.overlap > max_overlap_fraction_ * p_.radius[i])
                overlapBlowUp(i, g.overlap, p_.radius[i], fmt::format("wall '{}'", walls_[c.j].name).c_str());
            applyPoint(c, g, -1, &w, i, law_.k_n_pw, law_.mu_pw);
            if (contact_rolling) p_.torque[i] += rollingTorque(c, i, w.omega, law_.k_n_pw, c.f_n, p_.radius[i]);
            continue;
        }
        const ManifoldContact m = segmentPolygonManifold(w.a, w.b, p_, i, *polygons_);
        if (m.count == 0) { apart(c); continue; }
        for (int k = 0; k < m.count; ++k)
            if (m.overlap[k] > max_overlap_fraction_ * p_.radius[i])
                overlapBlowUp(i, m.overlap[k], p_.radius[i], fmt::format("wall '{}'", walls_[c.j].name).c_str());
        applyManifold(c, m, -1, &w, i, law_.k_n_pw, law_.mu_pw);
    }
}

} // namespace oh
