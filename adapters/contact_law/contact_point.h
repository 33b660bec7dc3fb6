#pragma once
// One contact point through the slots normal -> damping -> tangential: the pure kernel that every
// contact point goes through (a disc pair, a disc on a wall, each point of a polygon manifold).
// The rolling slot acts per contact (rolling.h), the paper's cap per particle.
#include "contact_law/damping.h"
#include "contact_law/hertz.h"
#include "contact_law/normal.h"
#include "contact_law/tangential.h"
#include "energy_balance.h"

#include <algorithm>

namespace oh {

struct PointParams {
    double k_n = 0;              ///< normal spring of this point, N/m per metre (hertz: (4/3) E*)
    double c_n = 0;              ///< normal dashpot of this point, N s/m per metre (hertz: per sqrt(a))
    bool friction = true;        ///< false: the tangential slot is `none`
    TangentialParams tangential; ///< spring, dashpot, mu, slip reset of this point
    /// Hertz + Mindlin (hertz.h): the springs are per metre of contact radius a, the dashpots per
    /// sqrt(a), and the normal force is not clamped.
    bool hertz = false;
};

struct PointMotion {
    double overlap_m = 0;   ///< > 0 when touching
    double approach_m_s = 0; ///< rate of change of the overlap (> 0 while the bodies approach)
    double slip_m_s = 0;    ///< relative tangential velocity of the second body along the tangent
    double contact_radius_m = 0; ///< hertz: a = sqrt(R* overlap); unused by the linear laws
};

struct PointForce {
    double f_n = 0;  ///< normal force, N/m, >= 0
    double f_t = 0;  ///< tangential force on the second body, N/m
    bool sliding = false;
};

/// The forces at one point; xi (m) is the point's tangential spring history.
/// Hertz + Mindlin: the springs at this contact radius, S ~ a, the dashpots C = 2 zeta sqrt(m* S) ~ sqrt(a).
inline PointForce evaluateHertzPoint(const PointParams& p, const PointMotion& m, double dt, double& xi)
{
    const double a = m.contact_radius_m, root_a = std::sqrt(a);
    const double f_n = p.k_n * a * m.overlap_m + p.c_n * root_a * m.approach_m_s;
    if (!p.friction) return PointForce{f_n, 0.0, false};
    TangentialParams t = p.tangential;
    t.k_t *= a;
    t.c_t *= root_a;
    // The slider holds no tension: while the dashpot pulls, the contact slides freely.
    const TangentialResult r = tangentialForce(t, std::max(f_n, 0.0), m.slip_m_s, dt, xi);
    return {f_n, r.force, r.sliding};
}

inline PointForce evaluatePoint(const PointParams& p, const PointMotion& m, double dt, double& xi)
{
    if (p.hertz) return evaluateHertzPoint(p, m, dt, xi);
    const double f_n = voigtNormalForce(normalSpringForce(p.k_n, m.overlap_m), p.c_n, m.approach_m_s);
    if (!p.friction) return {f_n, 0.0, false};
    const TangentialResult t = tangentialForce(p.tangential, f_n, m.slip_m_s, dt, xi);
    return {f_n, t.force, t.sliding};
}

/// The energy terms of the step evaluatePoint took (f its result, xi_old the history before it,
/// xi_new after, f_t_old the tangential force the point applied at the last step), by the same law.
inline ContactEnergy evaluatePointEnergy(const PointParams& p, const PointMotion& m, double dt, const PointForce& f,
                                         double xi_old, double xi_new, double f_t_old)
{
    // The tangential dashpot acts unless the slider holds the whole force.
    const bool dashpot_t = p.friction && (!f.sliding || p.tangential.reset == SlipReset::spring_dashpot);
    const double k_t = p.friction ? p.tangential.k_t : 0.0;
    const TangentialStep t{m.slip_m_s, xi_old, xi_new, f_t_old, f.f_t, f.sliding, dashpot_t};
    if (p.hertz)
        return hertzPointEnergy(p.k_n, k_t, p.c_n, p.tangential.c_t, m.overlap_m, m.contact_radius_m, m.approach_m_s,
                                dt, t);
    return pointEnergy(p.k_n, k_t, p.tangential.c_t, m.overlap_m, m.approach_m_s, dt, f.f_n, t);
}

} // namespace oh
