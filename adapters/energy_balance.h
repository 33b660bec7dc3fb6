#pragma once
// Energy balance of a World, J/m (per metre of thickness). Every term is computed at the force
// evaluation of a step, with the half-step velocities the contact law sees (v_{n+1/2}, so a
// displacement is dt v): the work of gravity, of moving walls and of a moving frame's fictitious
// forces comes in; the dashpots, the sliders, the rolling resistance and the paper's rotation cap
// dissipate; particles and walls taken away carry energy out. The kinetic and elastic energies are
// states. What the bookkeeping leaves over is the integrator's own error (energyResidual).
#include <cmath>

namespace oh {

/// One contact's terms for one step: elastic energies now, the others this step's increments.
struct ContactEnergy {
    double elastic_normal = 0, elastic_tangential = 0, elastic_rolling = 0;
    double normal_dashpot = 0, tangential_dashpot = 0, sliding = 0, rolling_dashpot = 0, rolling_slider = 0;
    double wall_work = 0; ///< done by a moving wall on the particle (wall contacts)
    /// Mindlin: the tangential spring's energy change as its stiffness follows the overlap at a
    /// kept history, which no force works for (signed, booked as energy in).
    double stiffness_change = 0;

    double elastic() const { return elastic_normal + elastic_tangential + elastic_rolling; }
    void add(const ContactEnergy& e)
    {
        elastic_normal += e.elastic_normal, elastic_tangential += e.elastic_tangential, elastic_rolling += e.elastic_rolling;
        normal_dashpot += e.normal_dashpot, tangential_dashpot += e.tangential_dashpot, sliding += e.sliding;
        rolling_dashpot += e.rolling_dashpot, rolling_slider += e.rolling_slider, wall_work += e.wall_work;
        stiffness_change += e.stiffness_change;
    }
};

/// The run's totals since the World was made. Plain data (checkpointed as raw bytes).
struct EnergyBalance {
    double initial = 0;       ///< kinetic + elastic when the World was made
    double gravity = 0;       ///< work of gravity (a turning gravity included)
    double walls = 0;         ///< work of moving walls on the particles
    double frame = 0;         ///< work of the frame's fictitious forces (hold frame)
    double added = 0;         ///< kinetic energy of particles added (pouring, layers)
    ContactEnergy contacts;   ///< elastic now; dissipation and wall work summed over the steps
    double rotation_cap = 0;  ///< spin taken by the paper's cap
    double removed = 0;       ///< kinetic + elastic energy of particles (sink, trim) and walls taken away

    /// Energy in: the start, work (signed), particles brought and Mindlin's stiffness change (signed).
    double in() const { return initial + gravity + walls + frame + added + contacts.stiffness_change; }
    double dissipated() const
    {
        const ContactEnergy& c = contacts;
        return c.normal_dashpot + c.tangential_dashpot + c.sliding + c.rolling_dashpot + c.rolling_slider + rotation_cap;
    }
};

/// What is left of the balance: kinetic + elastic + dissipated + removed - in, J/m.
inline double energyResidual(const EnergyBalance& b, double kinetic)
{
    return kinetic + b.contacts.elastic() + b.dissipated() + b.removed - b.in();
}

/// The scale the residual is judged against: the energy at the start and brought in, plus the
/// absolute value of each work term and of the stiffness change, J/m.
inline double energyScale(const EnergyBalance& b)
{
    return b.initial + b.added + std::abs(b.gravity) + std::abs(b.walls) + std::abs(b.frame)
           + std::abs(b.contacts.stiffness_change);
}

/// One step of a contact point's tangential element, as the law took it: the slip rate v_t, the
/// spring history before and after, and the force the element applied (f_t, signed as
/// tangentialForce's) at the last step's evaluation and at this one.
struct TangentialStep {
    double v_t, xi_old, xi_new, f_old, f_new;
    bool sliding;   ///< the slider acted
    bool dashpot_t; ///< the dashpot's force acted (not sliding, or sliding under spring_dashpot)
};

/// The tangential Voigt element and slider of one point: spring k_old at the last step's
/// evaluation and k_t at this one, dashpot c_t.
inline void tangentialEnergy(double k_old, double k_t, double c_t, double dt, const TangentialStep& s, ContactEnergy& e)
{
    e.elastic_tangential = 0.5 * k_t * s.xi_new * s.xi_new;
    const double mean_force = 0.5 * (k_old * s.xi_old + k_t * s.xi_new);
    if (!s.sliding) {
        if (s.dashpot_t) e.tangential_dashpot = c_t * s.v_t * s.v_t * dt;
    } else if (!s.dashpot_t) {
        // slip_reset = spring: the slider takes the part of the tangential displacement the
        // spring did not, at the spring's mean force over the step.
        e.sliding = mean_force * (s.xi_old + s.v_t * dt - s.xi_new);
    } else {
        // slip_reset = spring_dashpot: spring and dashpot together carry mu F_n, the spring reset
        // to mu F_n less the dashpot's force, so it swings with v_t from step to step. The two
        // elements cannot be told apart then: what the applied force put in over v_t dt, at its
        // mean over the step (as the integrator applies it), less what the spring stored at its
        // mean force, is booked to the slider (the dashpot's column holds only the steps not sliding).
        e.sliding = -0.5 * (s.f_old + s.f_new) * s.v_t * dt - mean_force * (s.xi_new - s.xi_old);
    }
    // A spring whose stiffness changed: what its energy changed beyond the work of that mean
    // force (zero for a constant k_t).
    e.stiffness_change = 0.5 * (k_t - k_old) * s.xi_old * s.xi_new;
}

/// One contact point's terms under the linear laws (hertz_line, hooke). k_n, k_t: the point's
/// springs; overlap and approach rate of the normal; f_n the normal force (clamped); t the
/// tangential step.
inline ContactEnergy pointEnergy(double k_n, double k_t, double c_t, double overlap, double approach, double dt,
                                 double f_n, const TangentialStep& t)
{
    ContactEnergy e;
    e.elastic_normal = 0.5 * k_n * overlap * overlap;
    // The normal force beyond the spring's: the dashpot's; clamped at zero, the spring energy lost
    // without work while the bodies part, at the spring's force halfway through the step (the
    // integrator applies each force over half a step before and after, so springs work at
    // their mean force).
    if (f_n > 0.0) e.normal_dashpot = (f_n - k_n * overlap) * approach * dt;
    else e.normal_dashpot = -k_n * (overlap - 0.5 * approach * dt) * approach * dt;
    tangentialEnergy(k_t, k_t, c_t, dt, t, e);
    return e;
}

/// One contact point's terms under Hertz + Mindlin (hertz.h): k_n, k_t per metre of the contact
/// radius a, c_n, c_t per sqrt(a); the other arguments as pointEnergy's.
inline ContactEnergy hertzPointEnergy(double k_n, double k_t, double c_n, double c_t, double overlap, double a,
                                      double approach, double dt, const TangentialStep& t)
{
    ContactEnergy e;
    const double root_a = std::sqrt(a);
    // The work of F = k_n a d with a ~ sqrt(d): the integral of F over d, (2/5) F d.
    e.elastic_normal = 2.0 / 5.0 * k_n * a * overlap * overlap;
    // The force is not clamped: the dashpot's c_n sqrt(a) times the approach acts throughout.
    e.normal_dashpot = c_n * root_a * approach * approach * dt;
    // Mindlin's history xi is a displacement, kept as a changes (LAMMPS `mindlin`, no rescaling),
    // so the spring k_t a changes its energy without work; the last step's a, at the overlap
    // d - approach dt.
    const double before = overlap - approach * dt;
    const double a_before = before > 0.0 ? a * std::sqrt(before / overlap) : 0.0;
    tangentialEnergy(k_t * a_before, k_t * a, c_t * root_a, dt, t, e);
    return e;
}

/// Rolling resistance terms of one contact: k_r the epsd spring (0 for constant_torque), torque
/// on the first body, omega_rel = omega_first - omega_second, theta_old/new the epsd history.
inline void rollingEnergy(double k_r, double torque, double omega_rel, double dt, double theta_old, double theta_new,
                          ContactEnergy& e)
{
    if (k_r == 0.0) {  // constant torque: a slider in rotation
        e.rolling_slider = -torque * omega_rel * dt;
        return;
    }
    e.elastic_rolling = 0.5 * k_r * theta_new * theta_new;
    e.rolling_dashpot = -(torque + k_r * theta_new) * omega_rel * dt;
    e.rolling_slider = 0.5 * k_r * (theta_old + theta_new) * (theta_old + omega_rel * dt - theta_new);
}

/// Spin energy the paper's cap takes in one half kick of a disc: the contact torque's work over
/// the half step (its mean spin) less the rotational energy the disc gained. Zero for a disc the
/// cap does not touch; for a locked disc at rest, zero too.
inline double capDissipation(double inertia, double h, double torque_contact, double omega_before, double omega_after)
{
    return h * torque_contact * 0.5 * (omega_before + omega_after)
           - 0.5 * inertia * (omega_after * omega_after - omega_before * omega_before);
}

} // namespace oh
