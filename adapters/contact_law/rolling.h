#pragma once
// Rolling sub-models. Two kinds act at different places in the step:
//  * per particle, after all contact torques are summed: the paper's cap (Yoshikawa et al. 2007,
//    sec. 4): while |M| <= M_lim = alpha m g r the particle does not rotate (omega = 0).
//    Above the cap the paper is silent; two readings:
//      paper_literal : the full moment M acts;
//      paper_reduced : the moment less the cap acts, M - sign(M) M_lim (a constant resistance).
//    The literal rule has no consistent answer for a disc on an incline with
//    alpha < sin(theta) < 3 alpha (locks, unlocks, chatters); the reduced one rolls at
//    a = (2/3) g (sin(theta) - alpha). Yet the literal reading (with the spring + dashpot slip
//    reset) is the one whose repose angles match the paper at 12 seeds (report/calibration.md),
//    so it is the default (its locking and unlocking on an incline is tested, test_rolling.cpp).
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
    // Selects, not branches: whether a particle is held flips at random across a packing.
    const bool held = std::abs(torque) <= m_lim;
    const double above = model == RollingModel::paper_literal ? torque : torque - std::copysign(m_lim, torque);
    return {held ? 0.0 : above, held};
}

struct RollingContactParams {
    double m_max = 0; ///< mu_r R_r F_n, N m/m: the torque cap (recomputed per step from F_n)
    double k_r = 0;   ///< epsd spring, N m/rad per metre
    double c_r = 0;   ///< epsd dashpot, N m s/rad per metre
    double f = 0;     ///< epsd: share of the dashpot that stays on at full mobilisation (0 or 1)
};

/// Rolling radius R_r of a contact (Ai et al. 2011, eq. 18): r_i r_j / (r_i + r_j) for two
/// particles; the particle's own radius against a wall (r_j = infinity).
inline double rollingRadius(double r_i, double r_j)
{
    return std::isfinite(r_j) ? r_i * r_j / (r_i + r_j) : r_i;
}

/// Equivalent rotational inertia of a contact for the epsd dashpot (Ai et al. 2011, eq. 24):
/// 1/I_r = 1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2), each term the inertia about the contact
/// point; against a wall (about_contact_j = infinity) I_r = I_i + m_i r_i^2.
inline double rollingInertia(double about_contact_i, double about_contact_j)
{
    if (!std::isfinite(about_contact_j)) return about_contact_i;
    return about_contact_i * about_contact_j / (about_contact_i + about_contact_j);
}

/// The per-contact rolling parameters for normal stiffness k_n (N/m per m), rolling friction
/// mu_r, epsd dashpot ratio eta_r, rolling radius r_r (m), inertia i_r (kg m^2/m), normal
/// force f_n (N/m). epsd: k_r = 2.25 k_n mu_r^2 R_r^2 (Ai et al., eq. 21),
/// c_r = eta_r 2 sqrt(I_r k_r) (eq. 24).
inline RollingContactParams rollingContactParams(RollingModel model, double k_n, double mu_r,
                                                 double eta_r, double f_limit, double r_r,
                                                 double i_r, double f_n)
{
    RollingContactParams p;
    p.m_max = mu_r * r_r * f_n;
    if (model == RollingModel::epsd) {
        p.k_r = 2.25 * k_n * mu_r * mu_r * r_r * r_r;
        p.c_r = eta_r * 2.0 * std::sqrt(i_r * p.k_r);
        p.f = f_limit;
    }
    return p;
}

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
    // Full mobilisation: the spring sits on the limit; the dashpot acts with the factor f
    // (Ai et al., eq. 25: f = 0 switches it off, as Lethe and LIGGGHTS do; f = 1 keeps it).
    const double m_lim = std::copysign(p.m_max, m_spring);
    theta_r = -m_lim / p.k_r;
    return m_lim - p.f * p.c_r * omega_rel;
}

} // namespace oh
