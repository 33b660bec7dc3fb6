// The World's energy balance (energy_balance.h). The contact stage leaves each contact's terms in
// contact_energy_ and the kick each disc's cap share in cap_loss_; the sums here run on one
// thread in pair-list and particle order, so the balance is the same bit for bit with any number
// of threads.
#include "world.h"

namespace oh {

void World::accountElastic()
{
    ContactEnergy now;
    for (const ContactEnergy& e : contact_energy_) {
        now.elastic_normal += e.elastic_normal;
        now.elastic_tangential += e.elastic_tangential;
        now.elastic_rolling += e.elastic_rolling;
    }
    ContactEnergy& c = energy_.contacts;
    c.elastic_normal = now.elastic_normal, c.elastic_tangential = now.elastic_tangential, c.elastic_rolling = now.elastic_rolling;
}

void World::accountStep()
{
    ContactEnergy step;
    for (const ContactEnergy& e : contact_energy_) step.add(e);
    ContactEnergy& c = energy_.contacts;
    c.elastic_normal = c.elastic_tangential = c.elastic_rolling = 0.0;  // states: replaced, not summed
    c.add(step);
    // Work over this step's displacement dt v (v: the half-step velocity the drift used).
    double gravity = 0.0, frame = 0.0;
    for (size_t i = 0; i < p_.size(); ++i) gravity += p_.mass[i] * gravity_.dot(p_.vel[i]) * dt_;
    if (frame_.active())
        for (size_t i = 0; i < p_.size(); ++i)
            frame += (p_.mass[i] * frame_.acceleration(p_.pos[i], p_.vel[i]).dot(p_.vel[i])
                      - p_.inertia[i] * frame_.alpha_rad_s2 * p_.omega[i]) * dt_;
    energy_.gravity += gravity;
    energy_.frame += frame;
    energy_.walls += step.wall_work;
}

void World::accountCap()
{
    if (!isParticleCap(law_.rolling)) return;
    double loss = 0.0;
    for (double d : cap_loss_) loss += d;
    energy_.rotation_cap += loss;
}

double World::pointTangentialStiffness(const Contact& c, bool wall) const
{
    const PairLaw& pl = pairLaw(c, wall);
    return (discContact(c, wall) ? 1.0 : 0.5) * pl.kappa * pl.k_n;
}

double World::partingEnergy(const Contact& c, size_t u) const
{
    // The Hertz/Mindlin springs stiffen with the contact radius, which is zero at parting.
    if (!c.touching || law_.normal == NormalModel::hertz) return 0.0;
    const bool wall = u >= contacts_.particle.size();
    double e = lostSpringEnergy(c, wall, nullptr, 0);  // every point's spring goes
    // The rolling spring: discs only (a polygon's xi[1] is its second point's spring, counted above).
    const bool rolls = discContact(c, wall);
    if (law_.rolling == RollingModel::epsd && rolls) {
        const double k_r = rollingParams(c, wall ? -1 : c.i, wall ? c.i : c.j, 0.0).k_r;
        e += 0.5 * k_r * c.theta_r() * c.theta_r();
    }
    return e;
}

double World::lostSpringEnergy(const Contact& c, bool wall, const ContactPointRow* rows, int count) const
{
    // Discs and spheres keep their one feature; Hertz acts on spheres only.
    double sum = 0.0;
    for (int q = 0; q < c.points; ++q) {
        bool kept = false;
        for (int k = 0; k < count; ++k) kept |= rows[k].feature == c.feature[q];
        if (!kept) sum += c.xi[q] * c.xi[q];
    }
    return sum == 0.0 ? 0.0 : 0.5 * pointTangentialStiffness(c, wall) * sum;
}

double World::particleKinetic(size_t i) const
{
    return 0.5 * (p_.mass[i] * p_.vel[i].squaredNorm() + p_.inertia[i] * p_.omega[i] * p_.omega[i]);
}

void World::accountRemoved(const std::vector<uint8_t>& particles, int wall)
{
    // contact_energy_ belongs to the pair lists of the last contact stage (empty after a restore).
    const size_t n_pair = contacts_.particle.size();
    double e = 0.0;
    for (size_t i = 0; i < particles.size(); ++i)
        if (particles[i]) e += particleKinetic(i);
    if (contact_energy_.size() == n_pair + contacts_.wall.size()) {
        ContactEnergy gone, &now = energy_.contacts;
        for (size_t u = 0; u < contact_energy_.size(); ++u) {
            const Contact& c = contactAt(u);
            const bool with = u < n_pair ? particles.size() && (particles[size_t(c.i)] || particles[size_t(c.j)])
                                         : (wall == c.j || (particles.size() && particles[size_t(c.i)]));
            if (with) gone.add(contact_energy_[u]);
        }
        // Their springs leave the elastic energy now, as the contacts leave the lists.
        now.elastic_normal -= gone.elastic_normal, now.elastic_tangential -= gone.elastic_tangential;
        now.elastic_rolling -= gone.elastic_rolling;
        e += gone.elastic();
    }
    energy_.removed += e;
}

} // namespace oh
