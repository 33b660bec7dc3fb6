// The contact stage of World::step as passes over one stream of contact points
// (contact_points.h). The candidate pairs are cut into blocks; in each block geometry emits the
// points, the contact law evaluates each one (contact_law/contact_point.h), and the points'
// forces are summed per contact and added to its bodies. The threads take slices of the
// particles with their contacts (World::ContactSlices); each particle's sum is made in the order
// of the pair lists, so the sums, and the run, are the same with any number of threads.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <fmt/format.h>
#include <omp.h>

#include "contact_geometry.h"
#include "contact_law/contact_point.h"
#include "parallel_for.h"
#include "polygon_contact.h"
#include "world.h"

namespace oh {
namespace {

/// Contacts per block: small enough that a block's points stay in the first-level cache.
constexpr size_t kBlock = 128;

/// The particle arrays the points read, by local pointer: a store into a row (an Eigen store
/// may alias anything) would otherwise make the compiler reload each array's address.
struct BodyArrays {
    const Vec2 *pos, *vel;
    const double *omega, *radius;
    explicit BodyArrays(const Particles& p) : pos(p.pos.data()), vel(p.vel.data()), omega(p.omega.data()), radius(p.radius.data()) {}
};

/// One point of contact c into `row`: kinematics, the point's share of the dashpots (split: 1 for a
/// disc's one point, 2 for a polygon's), and the spring carried over by feature (compactFeature; a
/// new feature starts unloaded). first < 0: the wall is first.
inline void writeRow(const BodyArrays& p, const Contact& c, size_t u, int first, const WallState* wall, int second,
                     const Vec2& normal, const Vec2& point, double overlap, uint8_t feature, int k, int count,
                     int split, bool hertz, ContactPointRow& row)
{
    row.contact = int32_t(u);
    row.first = first;
    row.second = second;
    row.pair = c.pair;
    row.normal = normal;
    row.point = point;
    const Vec2 v_first = wall ? wall->velocityAt(point) : Vec2(p.vel[first] + crossZ(p.omega[first], point - p.pos[first]));
    const Vec2 v_rel = p.vel[second] + crossZ(p.omega[second], point - p.pos[second]) - v_first;
    row.motion = PointMotion{overlap, -v_rel.dot(normal), v_rel.dot(perp(normal)), 0.0};
    if (hertz) {
        const double r_star = effectiveRadius(p.radius[second], wall ? INFINITY : p.radius[first]);
        row.motion.contact_radius_m = hertzContactRadius(r_star, overlap);
    }
    // Each point of a polygon's manifold carries half the pair's springs, with one point as with
    // two: a face contact is as stiff as a disc's at the same overlap, and the spring force stays
    // continuous as a point enters or leaves. A share of 1/count doubled a point's force as its
    // partner left and put energy in (README, "Polygons"). The dashpots keep the pair's damping
    // ratio on the springs the contact has: 1/sqrt(2) of the pair's on a lone point (its spring
    // is half the pair's), half on each of two. A dashpot's jump takes energy, never gives it.
    const double share = split == 1 ? 1.0 : (count == 1 ? M_SQRT1_2 : 0.5);
    row.root_m = share * c.root_m;
    row.xi = 0.0;
    for (int q = 0; q < c.points; ++q)
        if (c.feature[q] == feature) row.xi = c.xi[q];
    // The bytes last: a byte store may alias anything, and the reads above would be redone.
    row.feature = feature;
    row.k = uint8_t(k);
    row.count = uint8_t(count);
    row.split = uint8_t(split);
}

} // namespace

void World::contactForces()
{
    if (slices_dirty_) buildSlices();
    const size_t slices = slices_.pair_begin.size() - 1;
    // Zeroed by the slices (contactSlice).
    results_.resize(slices_.seam_contacts.size());
    results_touching_.resize(slices_.seam_contacts.size());
    blow_ups_.assign(2 * slices, BlowUp{});
    if (energy_on_) contact_energy_.resize(contacts_.particle.size() + contacts_.wall.size());
    // The seam sums wait for every slice's results, in the same region.
    const auto hit = [&] { return std::any_of(blow_ups_.begin(), blow_ups_.end(), [](const BlowUp& e) { return e.hit; }); };
    parallelSlicesThen(
        int(slices), parallel(), [&](size_t s) { contactSlice(s); },
        [&](size_t s) {
            if (!hit()) sumSeams(s, slices);
        });
    // The first in pair-list order is named: the slices' pairs, then the slices' wall contacts.
    for (const BlowUp& e : blow_ups_)
        if (e.hit) overlapBlowUp(e.particle, e.overlap, e.radius, e.other, e.wall);
}

void World::contactSlice(size_t slice)
{
    for (size_t i = slices_.particle_begin[slice]; i < slices_.particle_begin[slice + 1]; ++i) {
        p_.force[i] = p_.mass[i] * gravity_;
        p_.torque[i] = 0.0;
        p_.contact_count[i] = 0;
    }
    ContactPointStream& points = block_points_[slice];  // rows are written, not zeroed
    ContactEnergy* const energy = energy_on_ ? block_energy_[slice].data() : nullptr;
    const bool seams = !slices_.seam_particles.empty();
    const auto run = [&](size_t begin, size_t end, BlowUp& blow_up) {
        // The rows come in pair-list order, and so meet the seam contacts in theirs.
        const std::vector<uint32_t>& seam_contacts = slices_.seam_contacts;
        const auto rank = [&](size_t u) {
            return std::lower_bound(seam_contacts.begin(), seam_contacts.end(), uint32_t(u)) - seam_contacts.begin();
        };
        size_t seam_next = size_t(rank(begin));
        // Zeroed, as a seam contact whose bodies parted adds nothing to the seam sums: here, by the
        // thread that writes them. Zeroed all at once before the slices, on one thread, they cost
        // 3 % of a two-thread step at 30k discs, the lines coming over from the other core's cache.
        std::fill(results_.begin() + seam_next, results_.begin() + rank(end), ContactResult{});
        std::fill(results_touching_.begin() + seam_next, results_touching_.begin() + rank(end), uint8_t(0));
        for (size_t b = begin; b < end; b += kBlock) {
            const size_t count = emitContactPoints(b, std::min(end, b + kBlock), points.data(), blow_up);
            if (blow_up.hit) return;
            if (law_.normal == NormalModel::hertz) evaluateContactPoints<true>(points.data(), count, energy);
            else evaluateContactPoints<false>(points.data(), count, energy);
            if (energy)
                seams ? sumContactPoints<true, true>(points.data(), count, energy, seam_next)
                      : sumContactPoints<true, false>(points.data(), count, energy, seam_next);
            else
                seams ? sumContactPoints<false, true>(points.data(), count, nullptr, seam_next)
                      : sumContactPoints<false, false>(points.data(), count, nullptr, seam_next);
        }
    };
    const size_t n_pair = contacts_.particle.size();
    run(slices_.pair_begin[slice], slices_.pair_begin[slice + 1], blow_ups_[slice]);
    if (!blow_ups_[slice].hit)
        run(n_pair + slices_.wall_begin[slice], n_pair + slices_.wall_begin[slice + 1],
            blow_ups_[slices_.pair_begin.size() - 1 + slice]);  // after every slice's pairs
}

size_t World::emitContactPoints(size_t begin, size_t end, ContactPointRow* rows, BlowUp& blow_up)
{
    // Pairs, then particle-wall contacts; a disc pair (the common case) stays in the loop.
    const size_t n_pair = contacts_.particle.size();
    const bool hertz = law_.normal == NormalModel::hertz;  // spheres only: never with polygons
    const bool discs = p_.shapes.empty();
    const BodyArrays b(p_);
    const double max_overlap = max_overlap_fraction_;
    Contact* const pairs = contacts_.particle.data();
    WallContact* const walls = contacts_.wall.data();
    size_t count = 0;
    for (size_t u = begin; u < std::min(end, n_pair); ++u) {
        Contact& c = pairs[u];
        if (!discs && (!p_.isDisc(c.i) || !p_.isDisc(c.j))) {
            if (!polygons_->boxesOverlap(c.i, c.j)) {
                apart(c, u);
                continue;
            }
            count += size_t(emitManifoldPoints(u, rows + count, blow_up));
        } else {
            ContactPoint g;
            if (!discDiscContact(b.pos[c.i], b.radius[c.i], b.pos[c.j], b.radius[c.j], g)) {
                apart(c, u);
                continue;
            }
            const double r_min = std::min(b.radius[c.i], b.radius[c.j]);
            if (g.overlap > max_overlap * r_min) blowUp(blow_up, c, c.i, c.j, g.overlap, r_min);
            writeRow(b, c, u, c.i, nullptr, c.j, g.normal, g.point, g.overlap, 0, 0, 1, 1, hertz, rows[count++]);
        }
        if (blow_up.hit) return 0;
    }
    for (size_t u = std::max(begin, n_pair); u < end; ++u) {
        Contact& c = walls[u - n_pair];
        if (!discs && !p_.isDisc(c.i)) {
            count += size_t(emitManifoldPoints(u, rows + count, blow_up));
        } else {
            const WallState& w = wall_state_[c.j];
            ContactPoint g;
            if (!segmentDiscContact(w.a, w.b, b.pos[c.i], b.radius[c.i], g)) {
                apart(c, u);
                continue;
            }
            if (g.overlap > max_overlap * b.radius[c.i]) blowUp(blow_up, c, -1, c.i, g.overlap, b.radius[c.i]);
            writeRow(b, c, u, -1, &w, c.i, g.normal, g.point, g.overlap, 0, 0, 1, 1, hertz, rows[count++]);
        }
        if (blow_up.hit) return 0;
    }
    return count;
}

int World::emitManifoldPoints(size_t u, ContactPointRow* rows, BlowUp& blow_up)
{
    const bool wall = u >= contacts_.particle.size();
    Contact& c = contactAt(u);
    const WallState* w = wall ? &wall_state_[c.j] : nullptr;
    const int first = wall ? -1 : c.i, second = wall ? c.i : c.j;
    const double r_min = wall ? p_.radius[second] : std::min(p_.radius[first], p_.radius[second]);
    const ManifoldContact m = wall ? segmentPolygonManifold(w->a, w->b, p_, c.i, *polygons_) : particleManifold(p_, c.i, c.j, *polygons_, &c.axis);
    if (m.count == 0) {
        apart(c, u);
        return 0;
    }
    const BodyArrays b(p_);
    for (int k = 0; k < m.count; ++k) {
        if (m.overlap[k] > max_overlap_fraction_ * r_min) {
            blowUp(blow_up, c, first, second, m.overlap[k], r_min);
            return 0;
        }
        writeRow(b, c, u, first, w, second, m.normal, m.point[k], m.overlap[k], compactFeature(m.feature[k]), k, m.count, 2, false, rows[k]);
    }
    return m.count;
}

void World::blowUp(BlowUp& out, const Contact& c, int first, int second, double overlap, double r_min) const
{
    out = BlowUp{true, first >= 0 ? first : second, overlap, r_min, first >= 0 ? second : -1, first >= 0 ? -1 : c.j};
}

template <bool kHertz>
void World::evaluateContactPoints(ContactPointRow* rows, size_t count, ContactEnergy* energy) const
{
    // The pair's constants by the row's entry in the pair table: [particle pair, wall pair].
    // Locals: the byte store into a row may alias anything, the World's members included.
    const PairLaw* const table[2] = {law_.pairs.pp.data(), law_.pairs.pw.data()};
    const bool friction = law_.friction;
    const SlipReset reset = law_.reset;
    const double dt = dt_;
    for (size_t q = 0; q < count; ++q) {
        ContactPointRow& r = rows[q];
        const PairLaw& pl = table[r.first < 0][r.pair];
        const double k_n = (r.split > 1 ? 0.5 : 1.0) * pl.k_n;
        // Hertz: per metre of contact radius (hertz.h); spheres make one-point contacts only.
        const double c_n = r.root_m * pl.c_n_per_root_m, c_t = r.root_m * pl.c_t_per_root_m;
        const PointParams p = kHertz ? PointParams{kHertzNormal * pl.e_star, c_n, friction,
                                                  {kMindlin * pl.g_star, c_t, pl.mu, reset}, true}
                                    : PointParams{k_n, c_n, friction, {pl.kappa * k_n, c_t, pl.mu, reset}};
        const double xi_old = r.xi;
        const PointForce f = evaluatePoint(p, r.motion, dt, r.xi);
        r.f_n = f.f_n;
        r.f_t = f.f_t;
        r.sliding = f.sliding;
        if (energy) {
            // The point's force at the last step: the contact's, shared among its points (one
            // point for discs and spheres; a polygon's two points take half each).
            const Contact& c = contactAt(size_t(r.contact));
            const double f_t_old = c.touching && c.points == r.count ? c.f_t / r.count : 0.0;
            energy[q] = evaluatePointEnergy(p, r.motion, dt, f, xi_old, r.xi, f_t_old);
        }
    }
}

template <bool kEnergy, bool kSeams>
void World::sumContactPoints(const ContactPointRow* rows, size_t count, const ContactEnergy* energy, size_t& seam_next)
{
    // Ai et al.'s per-contact models; the paper's cap acts per particle (World::RotationCap).
    const bool rolling = law_.rolling == RollingModel::constant_torque || law_.rolling == RollingModel::epsd;
    // By local pointer: an Eigen store or a byte store may alias anything, and would make the
    // compiler reload every array's address at each point.
    Contact* const pairs = contacts_.particle.data();
    WallContact* const walls = contacts_.wall.data();
    const size_t n_pair = contacts_.particle.size();
    const Vec2* const pos = p_.pos.data();
    Vec2* const force_sum = p_.force.data();
    double* const torque_sum = p_.torque.data();
    uint16_t* const contact_count = p_.contact_count.data();
    const uint64_t* const seam_bits = slices_.seam_bits.data();
    const uint32_t* const seam_contacts = slices_.seam_contacts.data();
    const size_t n_seam = slices_.seam_contacts.size();
    Vec2 centre = Vec2::Zero();
    ContactResult out;
    ContactEnergy contact_energy;
    for (size_t q = 0; q < count; ++q) {
        const ContactPointRow& r = rows[q];
        const bool wall = r.first < 0;
        Contact& c = wall ? walls[size_t(r.contact) - n_pair] : pairs[r.contact];
        const int i = r.first, j = r.second;
        const Vec2 force = r.f_n * r.normal + r.f_t * perp(r.normal);
        if (r.k == 0) {
            out = ContactResult{};
            c.f_n = c.f_t = 0.0;
            c.sliding = false;
            centre = Vec2::Zero();
            contact_energy = ContactEnergy{};
            if constexpr (kEnergy) contact_energy.sliding = lostSpringEnergy(c, wall, rows + q, r.count);
        }
        if constexpr (kEnergy) {
            if (!c.touching) {
                // A contact's first step: the integrator applies each force half a step before
                // and half a step after its evaluation, so the dashpots of the first work over
                // a quarter less than c v^2 dt (with the last step's, this sums to the work done).
                ContactEnergy first = energy[q];
                first.normal_dashpot *= 0.75;
                first.tangential_dashpot *= 0.75;
                contact_energy.add(first);
            } else {
                contact_energy.add(energy[q]);
            }
            if (wall) contact_energy.wall_work += force.dot(wall_state_[c.j].velocityAt(r.point)) * dt_;
        }
        out.force += force;
        out.torque_second += cross(r.point - pos[j], force);
        if (!wall) out.torque_first -= cross(r.point - pos[i], force);
        c.f_n += r.f_n;
        c.f_t += r.f_t;
        c.sliding |= r.sliding;
        c.xi[r.k] = r.xi;
        c.feature[r.k] = r.feature;
        if (wall) centre += r.f_n * r.point;
        if (r.k + 1 < r.count) continue;
        // The manifold's last point: the contact's resultant is complete, then its rolling resistance.
        c.points = r.count;
        if (wall) {
            WallContact& wc = walls[size_t(r.contact) - n_pair];
            wc.normal = r.normal;
            wc.point = r.count > 1 && c.f_n > 0 ? Vec2(centre / c.f_n) : r.point;
        }
        c.touching = true;
        if (rolling && p_.isDisc(j) && (wall || p_.isDisc(i))) {
            const double wall_omega = wall ? wall_state_[c.j].omega : 0.0;
            const double m_first = rollingResistance(c, i, j, wall_omega, kEnergy ? &contact_energy : nullptr);
            out.torque_second -= m_first;
            out.torque_first += m_first;
            // The wall turns against the torque the contact puts on it.
            if (kEnergy && wall) contact_energy.wall_work -= m_first * wall_omega * dt_;
        }
        if constexpr (kEnergy) contact_energy_[size_t(r.contact)] = contact_energy;
        // A seam particle's share waits for sumSeams; the other body's is added here, in
        // pair-list order (its slice owns all its contacts). The seam contacts are met in order:
        // a cursor, not a lookup per contact, finds them (those that parted are passed over).
        bool seam_i = false, seam_j = false;
        if constexpr (kSeams) {
            while (seam_next < n_seam && seam_contacts[seam_next] < uint32_t(r.contact)) ++seam_next;
            if (seam_next < n_seam && seam_contacts[seam_next] == uint32_t(r.contact)) {
                results_[seam_next] = out;
                results_touching_[seam_next] = 1;
                seam_j = isSeam(seam_bits, size_t(j));
                seam_i = !wall && isSeam(seam_bits, size_t(i));
            }
        }
        if (!seam_j) {
            force_sum[j] += out.force;
            torque_sum[j] += out.torque_second;
            ++contact_count[j];
        }
        if (!wall && !seam_i) {
            force_sum[i] -= out.force;
            torque_sum[i] += out.torque_first;
            ++contact_count[i];
        }
    }
}

double World::rollingResistance(Contact& c, int i, int j, double wall_omega, ContactEnergy* e) const
{
    // Hertz's dashpot may pull at the end of an impact: no rolling resistance under tension.
    const RollingContactParams rp = rollingParams(c, i, j, std::max(c.f_n, 0.0));
    // rollingContactTorque gives the torque on the first body for omega_first - omega_second.
    const double omega_rel = (i < 0 ? wall_omega : p_.omega[i]) - p_.omega[j];
    const double theta_old = c.theta_r();
    const double m_first = rollingContactTorque(law_.rolling, rp, omega_rel, dt_, c.theta_r());
    if (e) rollingEnergy(rp.k_r, m_first, omega_rel, dt_, theta_old, c.theta_r(), *e);
    return m_first;
}

RollingContactParams World::rollingParams(const Contact& c, int i, int j, double f_n) const
{
    const bool wall = i < 0;
    const auto aboutContact = [&](int q) { return p_.inertia[q] + p_.mass[q] * p_.radius[q] * p_.radius[q]; };
    const double r_r = rollingRadius(p_.radius[j], wall ? INFINITY : p_.radius[i]);
    const double i_r = rollingInertia(aboutContact(j), wall ? INFINITY : aboutContact(i));
    const PairLaw& pl = pairLaw(c, wall);
    return rollingContactParams(law_.rolling, pl.k_n, pl.mu_r, law_.eta_r, law_.f_r, r_r, i_r, f_n);
}

void World::buildSlices()
{
    const size_t np = p_.size(), n_pair = contacts_.particle.size();
    const size_t slices = threads_ > 1 ? std::min(size_t(threads_), np) : 1;
    ContactSlices& cs = slices_;
    const auto firstOf = [](const auto& list, size_t p) {
        return size_t(std::partition_point(list.begin(), list.end(), [p](const Contact& c) { return size_t(c.i) < p; }) -
                      list.begin());
    };
    // Slices of equal work: as many contacts each, cut between two particles.
    const auto contactsBefore = [&](size_t p) { return firstOf(contacts_.particle, p) + firstOf(contacts_.wall, p); };
    const size_t n = n_pair + contacts_.wall.size();
    cs.particle_begin.resize(slices + 1);
    cs.pair_begin.resize(slices + 1);
    cs.wall_begin.resize(slices + 1);
    for (size_t s = 0; s <= slices; ++s) {
        size_t lo = s == 0 ? 0 : cs.particle_begin[s - 1], hi = np;  // the first p with contactsBefore(p) >= target
        const size_t target = s == slices ? n + 1 : n * s / slices;
        while (lo < hi) {
            const size_t mid = lo + (hi - lo) / 2;
            contactsBefore(mid) < target ? lo = mid + 1 : hi = mid;
        }
        cs.particle_begin[s] = s == slices ? np : lo;
        cs.pair_begin[s] = firstOf(contacts_.particle, cs.particle_begin[s]);
        cs.wall_begin[s] = firstOf(contacts_.wall, cs.particle_begin[s]);
    }
    // Each slice's point buffers, sized here, on this thread: the first allocation on another
    // thread opens its own malloc arena, resident for the rest of the run.
    block_points_.resize(slices);
    for (ContactPointStream& points : block_points_) points.resize(2 * kBlock);  // at most two points per contact
    if (energy_on_) {
        block_energy_.resize(slices);
        for (auto& energy : block_energy_) energy.resize(2 * kBlock);
    }
    cs.seam_particles.clear();
    cs.seam_contacts.clear();
    slices_dirty_ = false;
    if (slices == 1) return;
    // Nothing here grows a list on the other threads: the first allocation on a thread opens its
    // own malloc arena, and at a million discs the lists these passes once collected there held
    // 1 MiB, resident for the run. The threads count and write into lists sized on this one.
    //
    // The seam particles: second bodies of pairs whose first is in an earlier slice (a few rows
    // of particles where the slices meet, as the particles lie in space). The threads mark them
    // at once; an OR sets the same bits in any order.
    cs.seam_bits.assign((np + 63) / 64, 0);
    uint64_t* const bits = cs.seam_bits.data();
    parallelSlices(int(slices), parallel(), [&](size_t s) {
        for (size_t u = cs.pair_begin[s]; u < cs.pair_begin[s + 1]; ++u) {
            const size_t j = size_t(contacts_.particle[u].j);
            if (j >= cs.particle_begin[s + 1]) __atomic_fetch_or(&bits[j >> 6], uint64_t(1) << (j & 63), __ATOMIC_RELAXED);
        }
    });
    // A seam particle's index among them: the seam particles in the words before its own, and
    // below it in its word.
    std::vector<int32_t> before(cs.seam_bits.size() + 1, 0);
    for (size_t w = 0; w < cs.seam_bits.size(); ++w) before[w + 1] = before[w] + __builtin_popcountll(bits[w]);
    cs.seam_particles.reserve(size_t(before.back()));
    for (size_t w = 0; w < cs.seam_bits.size(); ++w)
        for (uint64_t b = bits[w]; b != 0; b &= b - 1) cs.seam_particles.push_back(int32_t(64 * w + size_t(__builtin_ctzll(b))));
    const auto seamIndex = [&](size_t p) {
        return size_t(before[p >> 6] + __builtin_popcountll(bits[p >> 6] & ((uint64_t(1) << (p & 63)) - 1)));
    };
    // The seam contacts, those with a seam particle, in pair-list order (the slices' pairs, then
    // their walls): counted per slice, then written into each slice's run of the list.
    const auto pairHasSeam = [&](size_t u) { return isSeam(size_t(contacts_.particle[u].i)) || isSeam(size_t(contacts_.particle[u].j)); };
    const auto wallHasSeam = [&](size_t w) { return isSeam(size_t(contacts_.wall[w].i)); };
    std::vector<size_t> at(2 * slices + 1, 0);  // slice s's pairs from at[s], its walls from at[slices + s]
    parallelSlices(int(slices), parallel(), [&](size_t s) {
        size_t pairs = 0, walls = 0;  // counted here, not in `at`: its entries share a cache line
        for (size_t u = cs.pair_begin[s]; u < cs.pair_begin[s + 1]; ++u) pairs += pairHasSeam(u);
        for (size_t w = cs.wall_begin[s]; w < cs.wall_begin[s + 1]; ++w) walls += wallHasSeam(w);
        at[s + 1] = pairs, at[slices + s + 1] = walls;
    });
    std::partial_sum(at.begin(), at.end(), at.begin());
    cs.seam_contacts.resize(at.back());
    parallelSlices(int(slices), parallel(), [&](size_t s) {
        size_t out = at[s];
        for (size_t u = cs.pair_begin[s]; u < cs.pair_begin[s + 1]; ++u)
            if (pairHasSeam(u)) cs.seam_contacts[out++] = uint32_t(u);
        out = at[slices + s];
        for (size_t w = cs.wall_begin[s]; w < cs.wall_begin[s + 1]; ++w)
            if (wallHasSeam(w)) cs.seam_contacts[out++] = uint32_t(n_pair + w);
    });
    // Each seam particle's entries, in the seam contacts' order, which is its pair-list order
    // (its walls follow its pairs on one thread too): a counting sort by seam particle, whose
    // starts end up in seam_start once each entry has moved its particle's on.
    const auto forEachEntry = [&](auto&& fn) {
        for (size_t rank = 0; rank < cs.seam_contacts.size(); ++rank) {
            const size_t u = cs.seam_contacts[rank];
            if (u >= n_pair) {
                fn(seamIndex(size_t(contacts_.wall[u - n_pair].i)), int32_t(2 * rank + 1));
                continue;
            }
            const Contact& c = contacts_.particle[u];
            if (isSeam(size_t(c.i))) fn(seamIndex(size_t(c.i)), int32_t(2 * rank));
            if (isSeam(size_t(c.j))) fn(seamIndex(size_t(c.j)), int32_t(2 * rank + 1));
        }
    };
    cs.seam_start.assign(cs.seam_particles.size() + 2, 0);
    forEachEntry([&](size_t k, int32_t) { ++cs.seam_start[k + 2]; });
    std::partial_sum(cs.seam_start.begin(), cs.seam_start.end(), cs.seam_start.begin());
    cs.seam_entries.resize(size_t(cs.seam_start.back()));
    forEachEntry([&](size_t k, int32_t entry) { cs.seam_entries[size_t(cs.seam_start[k + 1]++)] = entry; });
    cs.seam_start.pop_back();
}

void World::sumSeams(size_t share, size_t shares)
{
    const ContactSlices& cs = slices_;
    const size_t n = cs.seam_particles.size();
    for (size_t k = n * share / shares; k < n * (share + 1) / shares; ++k) {
        const size_t p = size_t(cs.seam_particles[k]);
        Vec2 f = p_.mass[p] * gravity_;
        double torque = 0.0;
        int count = 0;
        for (int32_t e = cs.seam_start[k]; e < cs.seam_start[k + 1]; ++e) {
            const int32_t entry = cs.seam_entries[size_t(e)];
            const ContactResult& r = results_[size_t(entry >> 1)];
            if (entry & 1) f += r.force, torque += r.torque_second;
            else f -= r.force, torque += r.torque_first;
            count += results_touching_[size_t(entry >> 1)];
        }
        p_.force[p] = f;
        p_.torque[p] = torque;
        p_.contact_count[p] = uint16_t(count);
    }
}

} // namespace oh
