#pragma once
// Rolling sub-models. Two kinds act at different places in the step:
//  * per particle, after all contact torques are summed: the paper's cap (Yoshikawa et al. 2007,
//    sec. 4): while |M| <= M_lim = alpha m g r the particle does not rotate (omega = 0).
//    Above the cap the paper is silent; two readings:
//      paper_literal : the full moment M acts;
//      paper_reduced : the moment less the cap acts, M - sign(M) M_lim (a constant resistance).
//    The literal rule has no consistent answer for a disc on an incline with
//    alpha < sin(theta) < 3 alpha (locks, unlocks, chatters); the reduced one rolls at
//    a = (2/3) g (sin(theta) - alpha). Hence paper_reduced is the default.
//  * per contact, like the tangential force (Ai, Chen, Rotter, Ooi, Powder Technol. 206, 2011):
//      constant_torque (type A): M_r = -sign(omega_rel) mu_r R_r F_n;
//      epsd (type C): spring k_r = 2.25 k_n mu_r^2 R_r^2 (eq. 21) + dashpot, capped at mu_r R_r F_n.
#include <cmath>

namespace oh {

enum class RollingModel { none, paper_reduced, paper_literal, constant_torque, epsd };

/// True for the models that act per particle on the summed moment.
inline bool isParticleCap(RollingModel m)
{
    return m == RollingModel::paper_reduced || m == RollingModel::paper_literal;
}

struct RotationCapResult {
    double torque;  ///< N m/m that drives the angular acceleration
    bool locked;    ///< the particle does not rotate this step
};

/// The paper's cap on the summed contact moment `torque` (N m/m) with limit m_lim (N m/m).
inline RotationCapResult applyRotationCap(RollingModel model, double torque, double m_lim)
{
    if (!isParticleCap(model)) return {torque, false};
    if (std::abs(torque) <= m_lim) return {0.0, true};
    if (model == RollingModel::paper_literal) return {torque, false};
    return {torque - std::copysign(m_lim, torque), false};
}

struct RollingContactParams {
    double m_max = 0; ///< mu_r R_r F_n, N m/m: the torque cap (recomputed per step from F_n)
    double k_r = 0;   ///< epsd spring, N m/rad per metre
    double c_r = 0;   ///< epsd dashpot, N m s/rad per metre
};

/// Rolling resistance torque on body i (body j gets the opposite) for a relative rotation rate
/// omega_rel = omega_i - omega_j (rad/s). theta_r (rad) is the epsd spring's history.
inline double rollingContactTorque(RollingModel model, const RollingContactParams& p,
                                   double omega_rel, double dt, double& theta_r)
{
    if (model == RollingModel::constant_torque) {
        if (omega_rel == 0.0) return 0.0;
        return -std::copysign(p.m_max, omega_rel);
    }
    if (model != RollingModel::epsd) return 0.0;
    theta_r += omega_rel * dt;
    const double m_spring = -p.k_r * theta_r;
    if (std::abs(m_spring) <= p.m_max) return m_spring - p.c_r * omega_rel;
    // Full mobilisation: the spring sits on the limit and the dashpot is off (Ai et al., eq. 25).
    const double m_lim = std::copysign(p.m_max, m_spring);
    theta_r = -m_lim / p.k_r;
    return m_lim;
}

} // namespace oh
