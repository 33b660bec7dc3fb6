#pragma once
// The stable time step of the explicit scheme (velocity Verlet, forces from half-step velocities).
//
// One contact is a damped oscillator x'' + 2 zeta w x' + w^2 x = 0 with w = sqrt(K / m_mode). The
// scheme is stable for dt < (2 / w) (sqrt(1 + zeta^2) - zeta): 2/w undamped, 0.83/w at zeta = 1.
// The modes checked, for the lightest particle (mass m, inertia I = iota m r^2):
//   normal,     particle-particle: K_n,pp with m/2;   particle-wall: K_n,pw with m
//   tangential: K_t = kappa K_n with 1/m_t = 1/m + r^2/I per free disc (m/6 pp, m/3 pw for a
//               solid disc); its damping ratio is zeta_t sqrt(m_eff/m_t), since C_t is set from
//               the translational m_eff (damping.h).
// A particle in a packing has several contacts, which raises its highest frequency; the safety
// factor (default 0.2) covers that.
// Hertz (spheres): the springs stiffen with the overlap, so the modes take the tangent stiffnesses
// S_n = 2 E* a, S_t = 8 G* a at the peak overlap of an undamped head-on impact at
// contact.impact_velocity (hertz.h): a stated bound, not a proof; a harder impact or a deeper
// static load makes the contact stiffer than the step assumed.
#include <string>
#include <vector>

#include "contact_law/contact_law.h"
#include "particles.h"

namespace oh {

struct TimeStepLimit {
    double critical_s = 0;  ///< the smallest of the mode limits below
    double normal_s = 0;
    double tangential_s = 0;
    std::string governing;  ///< which mode sets critical_s
};

/// Limits for the lightest particle: mass m_min (kg/m), radius r (m), inertia ratio iota = I/(m r^2).
TimeStepLimit criticalTimeStep(const ContactLaw& law, double m_min, double r_of_m_min, double iota);

/// Limits for a set of particles: the lightest one, with the smallest inertia ratio among them,
/// and the stiffest and most damped pairs among their materials and the walls' (wall_materials).
TimeStepLimit criticalTimeStep(const ContactLaw& law, const Particles& p,
                               const std::vector<uint8_t>& wall_materials = {kDefaultWallMaterial});

/// requested_s > 0 is checked against the limit (InputError printing it when above);
/// requested_s == 0 gives safety * critical.
double chooseTimeStep(double requested_s, double safety, const TimeStepLimit& limit);

} // namespace oh
