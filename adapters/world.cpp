#include "world.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <fmt/format.h>
#include <omp.h>

#include "contact_law/damping.h"
#include "contact_law/hertz.h"
#include "errors.h"
#include "parallel_for.h"

namespace oh {
namespace {

double smallestRadius(const Particles& p)
{
    double r = INFINITY;
    for (double ri : p.radius) r = std::min(r, ri);
    return r;
}

void segmentBox(const WallState& w, Vec2& lo, Vec2& hi)
{
    lo = w.a.cwiseMin(w.b);
    hi = w.a.cwiseMax(w.b);
}

} // namespace

World::World(const WorldDef& def, Particles particles, std::vector<WallDef> walls)
    : law_(resolveContactLawWithMaterials(def.contact, materialList(def.material, def.wall_material, def.materials), def.material_pairs)),
      max_overlap_fraction_(def.max_overlap_fraction),
      gravity_(def.gravity_m_s2),
      cap_g_(def.gravity_m_s2.norm()),
      p_(std::move(particles)),
      walls_(std::move(walls)),
      broadphase_(def.skin_fraction * smallestRadius(p_))
{
    if (def.threads < 0 || def.threads > 1024)
        throw InputError(fmt::format("threads = {}: out of range (allowed: 0 = all cores, or 1 to 1024)", def.threads));
    threads_ = def.threads > 0 ? def.threads : omp_get_max_threads();
    if (p_.size() == 0) throw InputError("particles: none to simulate (need at least 1)");
    if (!(def.skin_fraction > 0.0 && def.skin_fraction <= 2.0))
        throw InputError(fmt::format("world.skin_fraction = {}: out of range (allowed: (0, 2])", def.skin_fraction));
    if (!(def.max_overlap_fraction > 0.0 && def.max_overlap_fraction <= 1.0))
        throw InputError(fmt::format("world.max_overlap_fraction = {}: out of range (allowed: (0, 1])",
                                     def.max_overlap_fraction));
    for (size_t i = 0; i < p_.size(); ++i)
        if (!(p_.radius[i] > 0.0 && std::isfinite(p_.radius[i])))
            throw InputError(fmt::format("particles: particle {} has radius {} m (allowed: > 0)", i, p_.radius[i]));
    energy_on_ = def.energy_balance;
    if (def.reorder_every < 0)
        throw InputError(fmt::format("world.reorder_every = {}: out of range (allowed: 0 = never, or >= 1 steps)", def.reorder_every));
    reorder_every_ = def.reorder_every;
    checkReorder(p_);
    checkMaterials(p_);
    for (const WallDef& w : walls_)
        if (w.material >= law_.pairs.n)
            throw InputError(fmt::format("container: wall '{}' has material {} (allowed: 0 to {})", w.name, w.material, law_.pairs.n - 1));
    limit_ = criticalTimeStep(law_, p_, wallMaterials(walls_));
    dt_ = chooseTimeStep(def.time_step_s, def.time_step_safety, limit_);
    wall_proxy_.assign(walls_.size(), -1);
    wall_moved_.assign(walls_.size(), 0);
    for (const WallDef& wd : walls_) wall_state_.push_back(wallStateAt(wd, 0.0));
    ids_.resize(p_.size());
    std::iota(ids_.begin(), ids_.end(), 0);
    if (reorder_every_ > 0) permuteParticles(curveOrder());
    rebuildPairs({}, {});
    contactForces();
    rotationCap();
    if (energy_on_) {
        accountElastic();
        energy_.initial = kineticEnergy() + energy_.contacts.elastic();
    }
}

void World::checkMaterials(const Particles& p) const
{
    for (size_t i = 0; i < p.size(); ++i)
        if (p.material[i] >= law_.pairs.n || p.material[i] == kDefaultWallMaterial)
            throw InputError(fmt::format("particles: particle {} has material {} (allowed: 0 or 2 to {})", i, p.material[i],
                                         law_.pairs.n - 1));
}

void World::checkTimeStep()
{
    limit_ = criticalTimeStep(law_, p_, wallMaterials(walls_));
    if (dt_ > limit_.critical_s)
        throw InputError(fmt::format("time step {:.4g} s is unstable for the particles now in the "
                                     "world: the critical step is {:.4g} s", dt_, limit_.critical_s));
}

double World::rotationLimit(size_t i) const
{
    return isParticleCap(law_.rolling) && p_.isDisc(i) ? law_.alpha * p_.mass[i] * cap_g_ * p_.radius[i] : 0.0;
}

void World::rebuildPairs(const std::vector<Contact>& particle_history, const std::vector<WallContact>& wall_history)
{
    // The old lists go first, so that they and the new tree are never held at once; the history
    // must therefore not be the World's own lists (callers move them out first).
    contacts_ = ContactList();
    contact_energy_.clear();  // its entries belonged to the old lists
    slices_dirty_ = true;
    polygons_ = std::make_unique<Box2dPolygons>(p_, broadphase_.unitsPerMetre());
    polygons_now_ = size_t(std::count_if(p_.shape.begin(), p_.shape.end(), [](int32_t s) { return s >= 0; }));
    broadphase_.clear(!p_.shapes.empty());
    particle_proxy_.resize(p_.size());
    particle_moved_.assign(p_.size(), 1);
    for (size_t i = 0; i < p_.size(); ++i) {
        Vec2 lo, hi;
        treeBox(i, lo, hi);
        particle_proxy_[i] = broadphase_.add(BodyRef(i), lo, hi);
    }
    for (size_t w = 0; w < walls_.size(); ++w) {
        wall_proxy_[w] = -1;
        wall_moved_[w] = wall_state_[w].active;
        if (!wall_state_[w].active) continue;
        Vec2 lo, hi;
        segmentBox(wall_state_[w], lo, hi);
        wall_proxy_[w] = broadphase_.add(wallRef(int(w)), lo, hi);
    }
    contacts_.update(broadphase_, particle_proxy_, wall_proxy_, particle_moved_, wall_moved_,
                     [this](Contact& c, bool wall) { initContact(c, wall); });
    contacts_.restoreHistory(particle_history, wall_history);
#ifdef __GLIBC__
    // The tree grows by doubling and the fresh pairs are collected before the merge: glibc keeps
    // such freed blocks in the heap (its mmap threshold rises as big blocks are freed), resident
    // for the whole run. A million discs held 45 MB of them; they go back to the system.
    malloc_trim(0);
#endif
}

void World::addParticles(const Particles& more)
{
    checkMaterials(more);
    checkReorder(more);
    const size_t first = p_.size();
    for (size_t k = 0; k < more.size(); ++k) ids_.push_back(int32_t(first + k));
    const int32_t shape_offset = int32_t(p_.shapes.size());
    forEachParticleArray(p_, more, [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); });
    p_.shapes.insert(p_.shapes.end(), more.shapes.begin(), more.shapes.end());
    for (size_t i = first; i < p_.size(); ++i)
        if (p_.shape[i] >= 0) p_.shape[i] += shape_offset;
    for (size_t i = first; i < p_.size(); ++i) p_.force[i] = p_.mass[i] * gravity_;
    if (energy_on_)
        for (size_t i = first; i < p_.size(); ++i) energy_.added += particleKinetic(i);
    checkTimeStep();
    // The settled bed keeps its springs: moved out, since rebuildPairs empties the lists first.
    const std::vector<Contact> particle_history = std::move(contacts_.particle);
    const std::vector<WallContact> wall_history = std::move(contacts_.wall);
    rebuildPairs(particle_history, wall_history);
}

void World::removeParticles(const std::vector<uint8_t>& remove)
{
    std::vector<int32_t> new_index(p_.size(), -1);
    int32_t n = 0;
    for (size_t i = 0; i < p_.size(); ++i)
        if (!remove[i]) new_index[i] = n++;
    if (size_t(n) == p_.size()) return;
    if (energy_on_) accountRemoved(remove, -1);
    // The survivors' ids close up in id order, as their indices would without reordering.
    std::vector<int32_t> rank(p_.size());  // by id: then how many survivors have a smaller id
    for (size_t i = 0; i < p_.size(); ++i) rank[size_t(ids_[i])] = !remove[i];
    std::exclusive_scan(rank.begin(), rank.end(), rank.begin(), 0);
    for (int32_t& id : ids_) id = rank[size_t(id)];
    auto compact = [&](auto& a) {
        size_t out = 0;
        for (size_t i = 0; i < a.size(); ++i)
            if (!remove[i]) a[out++] = a[i];
        a.resize(out);
    };
    forEachParticleArray(p_, p_, [&](auto& a, const auto&) { compact(a); });
    compact(ids_);
    // The index map is monotone, so the lists stay sorted by (i, j).
    auto remap = [&](auto list, bool wall) {
        size_t out = 0;
        for (auto& c : list) {
            if (new_index[c.i] < 0 || (!wall && new_index[c.j] < 0)) continue;
            c.i = new_index[c.i];
            if (!wall) c.j = new_index[c.j];
            list[out++] = c;
        }
        list.resize(out);
        return list;
    };
    rebuildPairs(remap(std::move(contacts_.particle), false), remap(std::move(contacts_.wall), true));
}

void World::restore(double time_s, int64_t step, Particles particles,
                    const std::vector<Contact>& particle_contacts, const std::vector<WallContact>& wall_contacts)
{
    time_s_ = time_s;
    step_ = step;
    checkMaterials(particles);
    p_ = std::move(particles);
    ids_.resize(p_.size());  // the saved order becomes the ids
    std::iota(ids_.begin(), ids_.end(), 0);
    for (size_t w = 0; w < walls_.size(); ++w) wall_state_[w] = wallStateAt(walls_[w], time_s_);
    checkTimeStep();
    rebuildPairs(particle_contacts, wall_contacts);
}

void World::initContact(Contact& c, bool wall) const
{
    const double m_eff = reducedMass(p_.mass[c.i], wall ? INFINITY : p_.mass[c.j]);
    const PairTable& t = law_.pairs;
    c.pair = uint16_t(wall ? t.wallPair(p_.material[c.i], walls_[c.j].material) : t.particlePair(p_.material[c.i], p_.material[c.j]));
    c.root_m = std::sqrt(m_eff);
}

void World::step()
{
    kickDrift(true);
    time_s_ += dt_;
    ++step_;
    moveWalls();
    findPairs();
    contactForces();
    frameForces();
    if (energy_on_) accountStep();
    kick();
    if (energy_on_) accountCap();
    if (reorder_every_ > 0 && step_ % reorder_every_ == 0) reorderAlongCurve();
}

void World::computeForces()
{
    kickDrift(false);
    findPairs();
    contactForces();
    frameForces();
    rotationCap();
}

void World::frameForces()
{
    const FrameMotion& f = frame_;
    if (!f.active()) return;
    parallelFor(int64_t(p_.size()), threads_, parallel(), [&](int64_t i) {
        // The velocity is the half-step one the contact dashpots see too (kickDrift): the
        // Coriolis force lags by dt/2, an error of order omega dt, and does no work either way.
        p_.force[i] += p_.mass[i] * f.acceleration(p_.pos[i], p_.vel[i]);
        p_.torque[i] -= p_.inertia[i] * f.alpha_rad_s2;
    });
}

void World::advanceTo(double t_end_s)
{
    while (time_s_ < t_end_s - 0.5 * dt_) step();
}

namespace {

/// The first half kick and the drift of particles [begin, end). The arrays as parameters: an
/// Eigen store may alias anything, and would make the compiler reload every array's address
/// from a struct or closure at each particle.
void kickDriftRange(size_t begin, size_t end, double h, double dt, Vec2* vel, Vec2* pos, double* omega, double* angle,
                    const Vec2* force, const double* mass, const double* torque, const double* inertia)
{
    for (size_t i = begin; i < end; ++i) {
        vel[i] += (h / mass[i]) * force[i];
        omega[i] += h * torque[i] / inertia[i];
        pos[i] += dt * vel[i];
        angle[i] += dt * omega[i];
    }
}

/// Particles per chunk of kickDrift: their positions are tested against the fat boxes while
/// they are still in the first-level cache.
constexpr size_t kDriftChunk = 512;

} // namespace

void World::kickDrift(bool drift)
{
    // The fat-box test of findPairs comes with the drift, chunk by chunk, in the same parallel
    // region: it reads only the particles' boxes, which moveWalls (between the two) leaves alone.
    // With polygons each chunk is turned first (its poses and outlines' boxes), once per step for
    // the manifolds and the test alike.
    const size_t n = p_.size();
    const int slices = parallel() ? threads_ : 1;
    leaving_.assign(size_t(slices), 0);
    const bool polygons = !p_.shapes.empty();
    parallelSlices(slices, parallel(), [&](size_t s) {
        const size_t end = n * (s + 1) / size_t(slices);
        bool left = false;
        for (size_t b = n * s / size_t(slices); b < end; b += kDriftChunk) {
            const size_t e = std::min(end, b + kDriftChunk);
            if (drift)
                kickDriftRange(b, e, 0.5 * dt_, dt_, p_.vel.data(), p_.pos.data(), p_.omega.data(), p_.angle.data(),
                               p_.force.data(), p_.mass.data(), p_.torque.data(), p_.inertia.data());
            if (polygons) {
                polygons_->turn(p_, b, e);
                left |= broadphase_.leavingBoxes(b, e, particle_proxy_.data(), polygons_->boxes().data(), p_.vel.data(), dt_,
                                                 particle_moved_.data());
            } else {
                left |= broadphase_.leavingCircles(b, e, particle_proxy_.data(), p_.pos.data(), p_.radius.data(),
                                                   p_.vel.data(), dt_, particle_moved_.data());
            }
        }
        leaving_[s] = left;
    });
}

void World::moveWalls()
{
    for (size_t w = 0; w < walls_.size(); ++w) {
        wall_moved_[w] = 0;
        if (wall_proxy_[w] < 0) continue;
        const WallState before = wall_state_[w];
        wall_state_[w] = wallStateAt(walls_[w], time_s_);
        if (!wall_state_[w].active) {
            if (energy_on_) accountRemoved({}, int(w));
            broadphase_.remove(wall_proxy_[w]);
            wall_proxy_[w] = -1;
            contacts_.dropWall(int(w));
            slices_dirty_ = true;
            continue;
        }
        if (wall_state_[w].a == before.a && wall_state_[w].b == before.b) continue;
        Vec2 lo, hi;
        segmentBox(wall_state_[w], lo, hi);
        wall_moved_[w] = broadphase_.move(wall_proxy_[w], lo, hi, wall_state_[w].a - before.a);
    }
}

void World::treeBox(size_t i, Vec2& lo, Vec2& hi) const
{
    if (!p_.shapes.empty()) {
        lo = polygons_->boxes()[i].lo(), hi = polygons_->boxes()[i].hi();
        return;
    }
    const Vec2 r(p_.radius[i], p_.radius[i]);
    lo = p_.pos[i] - r, hi = p_.pos[i] + r;
}

void World::findPairs()
{
    bool any = false;
    for (uint8_t m : wall_moved_) any |= m != 0;
    // Which particles left their fat boxes (kickDrift, on all threads). The tree
    // takes them one at a time in index order, as when every particle went through move().
    if (std::find(leaving_.begin(), leaving_.end(), 1) != leaving_.end())
        for (size_t i = 0; i < p_.size(); ++i) {
            if (!particle_moved_[i]) continue;
            Vec2 lo, hi;
            treeBox(i, lo, hi);
            particle_moved_[i] = broadphase_.move(particle_proxy_[i], lo, hi, dt_ * p_.vel[i]);
            any |= particle_moved_[i] != 0;
        }
    if (!any) return;
    slices_dirty_ |= contacts_.update(broadphase_, particle_proxy_, wall_proxy_, particle_moved_, wall_moved_,
                                      [this](Contact& c, bool wall) { initContact(c, wall); });
}

void World::overlapBlowUp(int i, double overlap, double r, int other, int wall) const
{
    const std::string with = other >= 0 ? fmt::format("particle {}", other) : fmt::format("wall '{}'", walls_[wall].name);
    const PairLaw& pl = other >= 0 ? law_.pairs.pp[law_.pairs.particlePair(p_.material[i], p_.material[other])]
                                   : law_.pairs.pw[law_.pairs.wallPair(p_.material[i], walls_[wall].material)];
    // Hertz's tangent stiffness at this overlap: S_n = 2 E* sqrt(R* d).
    const double k_n = law_.normal != NormalModel::hertz ? pl.k_n
                       : kHertzTangent * pl.e_star *
                             hertzContactRadius(effectiveRadius(p_.radius[i], other >= 0 ? p_.radius[other] : INFINITY), overlap);
    throw SimulationError(fmt::format(
        "blow-up at step {} (t = {:.6g} s): particle {} at ({:.6g}, {:.6g}) m overlaps {} by "
        "{:.3g} mm = {:.0f} % of the radius (limit {:.0f} %). Likely cause: the time step "
        "({:.3g} s, critical {:.3g} s) is too large for the stiffness (K_n = {:.3g} N/m), the "
        "material is too soft for the load, or a wall is driven into the packing too fast.",
        step_, time_s_, i, p_.pos[i].x(), p_.pos[i].y(), with, overlap * 1e3,
        100.0 * overlap / r, 100.0 * max_overlap_fraction_, dt_, limit_.critical_s, k_n));
}

World::RotationCap World::rotationCapPass()
{
    if (!isParticleCap(law_.rolling)) return RotationCap{};
    if (energy_on_) cap_torque_.resize(p_.size());
    return RotationCap{law_.rolling,    p_.shape.data(), p_.mass.data(), p_.radius.data(), law_.alpha, cap_g_,
                       p_.torque.data(), p_.locked.data(), energy_on_ ? cap_torque_.data() : nullptr};
}

void World::rotationCap()
{
    const RotationCap cap = rotationCapPass();
    if (cap.model == RollingModel::none) return;
    parallelFor(int64_t(p_.size()), threads_, parallel(), [=](int64_t i) { cap(i); });
}

void World::kick()
{
    // The paper's cap first, particle by particle in the same pass: one parallel region, not two.
    const RotationCap cap = rotationCapPass();
    const bool capped = cap.model != RollingModel::none;
    const double h = 0.5 * dt_, locked_spin = locked_spin_;
    const int64_t n = int64_t(p_.size());
    const bool cap_loss = energy_on_ && isParticleCap(law_.rolling);
    if (cap_loss) cap_loss_.assign(p_.size(), 0.0);
    // By local pointer, as in kickDrift.
    Vec2* vel = p_.vel.data();
    double* omega = p_.omega.data();
    const Vec2 *force = p_.force.data(), *pos = p_.pos.data();
    const double *mass = p_.mass.data(), *torque = p_.torque.data(), *inertia = p_.inertia.data();
    const uint8_t* locked = p_.locked.data();
    // The first particle with a non-finite state, n when none.
    const int64_t bad = parallelFirst(n, threads_, parallel(), [=](int64_t i) {
        if (capped) cap(i);
        const double omega_half = omega[i];
        vel[i] += (h / mass[i]) * force[i];
        omega[i] = locked[i] ? locked_spin : omega[i] + h * torque[i] / inertia[i];
        if (cap_loss && p_.isDisc(size_t(i)) && (locked[i] || cap_torque_[i] != torque[i])) {
            // This half kick, and the next step's first one, which will use the same capped torque.
            const double omega_next = omega[i] + h * torque[i] / inertia[i];
            cap_loss_[i] = capDissipation(inertia[i], h, cap_torque_[i], omega_half, omega[i])
                           + capDissipation(inertia[i], h, cap_torque_[i], omega[i], omega_next);
        }
        return !std::isfinite(vel[i].x() + vel[i].y() + omega[i] + pos[i].x() + pos[i].y());
    });
    if (bad < n)
        throw SimulationError(fmt::format(
            "blow-up at step {} (t = {:.6g} s): particle {} has a non-finite position or "
            "velocity. Likely cause: the time step ({:.3g} s, critical {:.3g} s) or a "
            "non-finite input (force, stiffness, gravity).",
            step_, time_s_, bad, dt_, limit_.critical_s));
}

double World::kineticEnergy() const
{
    double e = 0.0;
    for (size_t i = 0; i < p_.size(); ++i) e += p_.kineticEnergy(i);
    return e;
}

double World::rotationalKineticEnergy() const
{
    double e = 0.0;
    for (size_t i = 0; i < p_.size(); ++i) e += 0.5 * p_.inertia[i] * p_.omega[i] * p_.omega[i];
    return e;
}

double World::totalMass() const
{
    double m = 0.0;
    for (double mi : p_.mass) m += mi;
    return m;
}

} // namespace oh
