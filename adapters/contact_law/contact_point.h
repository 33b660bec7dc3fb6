#pragma once
// One contact point through the slots normal -> damping -> tangential: the pure kernel that every
// contact point goes through (a disc pair, a disc on a wall, each point of a polygon manifold).
// The rolling slot acts per contact (rolling.h), the paper's cap per particle.
#include "contact_law/damping.h"
#include "contact_law/normal.h"
#include "contact_law/tangential.h"

namespace oh {

struct PointParams {
    double k_n = 0;              ///< normal spring of this point, N/m per metre
    double c_n = 0;              ///< normal dashpot of this point, N s/m per metre
    bool friction = true;        ///< false: the tangential slot is `none`
    TangentialParams tangential; ///< spring, dashpot, mu, slip reset of this point
};

struct PointMotion {
    double overlap_m = 0;   ///< > 0 when touching
    double approach_m_s = 0; ///< rate of change of the overlap (> 0 while the bodies approach)
    double slip_m_s = 0;    ///< relative tangential velocity of the second body along the tangent
};

struct PointForce {
    double f_n = 0;  ///< normal force, N/m, >= 0
    double f_t = 0;  ///< tangential force on the second body, N/m
    bool sliding = false;
};

/// The forces at one point; xi (m) is the point's tangential spring history.
inline PointForce evaluatePoint(const PointParams& p, const PointMotion& m, double dt, double& xi)
{
    const double f_n = voigtNormalForce(normalSpringForce(p.k_n, m.overlap_m), p.c_n, m.approach_m_s);
    if (!p.friction) return {f_n, 0.0, false};
    const TangentialResult t = tangentialForce(p.tangential, f_n, m.slip_m_s, dt, xi);
    return {f_n, t.force, t.sliding};
}

} // namespace oh
