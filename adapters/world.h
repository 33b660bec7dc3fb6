#pragma once
// The DEM world: particles, walls, contacts, and the step as a sequence of named stages.
//
//   kickDrift        v += dt/2 F/m, x += dt v                 (velocity Verlet, first half),
//                    and which particles left their fat boxes
//   moveWalls        prescribed wall motion, removals
//   findPairs        Box2D tree -> candidate pairs (contact_list.h)
//   contactForces    blocks of pairs: emit points -> normal, damping, tangential -> sum per
//                    contact (+ rolling); then each particle's sum, in pair-list order
//                    (world_contacts.cpp; the same with any number of threads)
//   frameForces      fictitious forces of a moving frame (a rolling hold), when one is set
//   kick             the paper's cap on the summed moment (per particle), then
//                    v += dt/2 F/m; checks for NaN / runaway overlap
#include <algorithm>
#include <cstdint>
#include <vector>

#include "box2d_broadphase.h"
#include "contact_law/contact_law.h"
#include "contact_list.h"
#include "contact_points.h"
#include "energy_balance.h"
#include "material.h"
#include "polygon_contact.h"
#include "particles.h"
#include "time_step.h"
#include "walls.h"

namespace oh {

struct WorldDef {
    Vec2 gravity_m_s2 = Vec2(0, -9.81);
    double time_step_s = 0;           ///< 0: time_step_safety * critical step
    double time_step_safety = 0.2;
    /// Threads of the contact and integration stages; 0: OpenMP's default (OMP_NUM_THREADS or
    /// the cores). The results do not depend on it (the sums run in a fixed order).
    int threads = 1;
    /// A contact whose overlap exceeds this fraction of the smaller radius stops the run.
    double max_overlap_fraction = 0.5;
    /// Broadphase skin as a fraction of the smallest radius (see box2d_broadphase.h).
    double skin_fraction = 0.25;
    /// Keeps the energy balance (energy_balance.h) every step: a serial pass over the contacts
    /// and particles, so off unless asked for (orehold_bench runs without it).
    bool energy_balance = false;
    /// Renumbers the particles along a Z-order curve (space_filling_curve.h) when the World is
    /// made and every this many steps, so that neighbours sit near each other in memory; 0: never
    /// (the default: the app addresses particles by index). Discs only: with polygons it is refused.
    /// particleIds() maps the new numbers to the old.
    int reorder_every = 0;
    MaterialDef material;
    WallMaterialDef wall_material;
    /// Named materials after the two defaults (materialList) and the pairs given explicitly;
    /// Particles::material and WallDef::material index that list.
    std::vector<NamedMaterial> materials;
    std::vector<MaterialPairDef> material_pairs;
    ContactLawDef contact;
};

/// The motion of a non-inertial frame the world is solved in (the hold, rolling about `centre`):
/// every particle gets the force m (-a0 - alpha x r - omega x (omega x r) - 2 omega x v), r = x -
/// centre, and the torque -I alpha (its spin is relative to the frame, its angular momentum is
/// not). Everything in the frame's own axes; gravity, turned into them, is set apart (setGravity).
struct FrameMotion {
    double omega_rad_s = 0;                  ///< the frame's rotation rate
    double alpha_rad_s2 = 0;                 ///< and its rate of change
    Vec2 centre_acceleration_m_s2 = Vec2::Zero(); ///< a0: of the centre, relative to inertial space
    Vec2 centre_m = Vec2::Zero();

    bool active() const { return omega_rad_s != 0 || alpha_rad_s2 != 0 || centre_acceleration_m_s2 != Vec2::Zero(); }
    /// The fictitious acceleration of a particle at x moving at v (relative to the frame).
    Vec2 acceleration(const Vec2& x, const Vec2& v) const
    {
        const Vec2 r = x - centre_m;
        // Translational, Euler, centrifugal (-omega x (omega x r) = omega^2 r in the plane) and Coriolis.
        return -centre_acceleration_m_s2 - crossZ(alpha_rad_s2, r) + (omega_rad_s * omega_rad_s) * r
               - 2.0 * crossZ(omega_rad_s, v);
    }
};

class World {
public:
    World(const WorldDef& def, Particles particles, std::vector<WallDef> walls);

    void step();
    /// The force stages of step() alone on the current state, without integrating: a loading
    /// rig prescribes positions and velocities and reads the forces back. Each call advances
    /// the contact springs by one time step.
    void computeForces();
    /// Steps until time() >= t_end_s (at least the steps that fit).
    void advanceTo(double t_end_s);

    /// The threads a step runs on now: WorldDef::threads, or 1 below kParallelWork.
    int stageThreads() const { return parallel() ? threads_ : 1; }
    double time() const { return time_s_; }
    int64_t stepCount() const { return step_; }
    double timeStep() const { return dt_; }
    const TimeStepLimit& timeStepLimit() const { return limit_; }
    const ContactLaw& law() const { return law_; }
    /// Particle i's rotation cap, the paper's M_lim = alpha m g r, N m/m (0 for other laws and
    /// polygons); made from mass and radius where it is used, not kept per particle.
    double rotationLimit(size_t i) const;

    const Particles& particles() const { return p_; }
    Particles& particles() { return p_; }
    const std::vector<WallDef>& walls() const { return walls_; }
    const std::vector<WallState>& wallStates() const { return wall_state_; }
    const ContactList& contacts() const { return contacts_; }
    /// Per particle, the index it would have without reordering (WorldDef::reorder_every): its
    /// place in the order particles were given, added and removed in.
    const std::vector<int32_t>& particleIds() const { return ids_; }

    /// Prescribes a wall's motion from now on (events: removal, tilting). Times are absolute.
    void setWallMotion(int wall, const WallMotionDef& motion) { walls_[wall].motion = motion; }

    /// The gravity vector may change during a run (tilting the hold by rotating gravity).
    void setGravity(const Vec2& g_m_s2) { gravity_ = g_m_s2; }
    const Vec2& gravity() const { return gravity_; }

    /// Solves in a moving frame from now on (FrameMotion{}: an inertial one again).
    void setFrameMotion(const FrameMotion& f) { frame_ = f; }
    const FrameMotion& frameMotion() const { return frame_; }
    /// The spin the paper's cap holds a locked disc at (0 by default): the container's rotation
    /// rate while its walls turn, so that cargo at rest in a rolling hold turns with it, as it
    /// does when the hold frame is solved in.
    void setLockedSpin(double omega_rad_s) { locked_spin_ = omega_rad_s; }

    /// Translational + rotational kinetic energy, J/m.
    double kineticEnergy() const;
    double rotationalKineticEnergy() const;
    double totalMass() const;

    /// The energy balance since the World was made (WorldDef::energy_balance; zeros without it).
    bool keepsEnergyBalance() const { return energy_on_; }
    const EnergyBalance& energyBalance() const { return energy_; }
    /// Puts back a saved balance (checkpoints).
    void setEnergyBalance(const EnergyBalance& b) { energy_ = b; }

    /// Adds particles during a run (pouring in layers). They must not overlap anything much.
    void addParticles(const Particles& more);
    /// Removes the particles for which remove[i] != 0 (a sink for discharged particles);
    /// the others keep their order and contact history.
    void removeParticles(const std::vector<uint8_t>& remove);

    /// Puts the world in a saved state: clock, particles (all arrays), contact springs.
    /// The contact lists must be sorted by (i, j), as contacts() keeps them.
    void restore(double time_s, int64_t step, Particles particles,
                 const std::vector<Contact>& particle_contacts, const std::vector<WallContact>& wall_contacts);

private:
    /// The first half kick and the drift (drift false: not, as in computeForces), with the
    /// fat-box test of findPairs in the same pass: which particles left their fat boxes, into
    /// particle_moved_ and leaving_.
    void kickDrift(bool drift);
    std::vector<uint8_t> leaving_;  ///< per slice of kickDrift: whether one of its particles left
    void moveWalls();
    void findPairs();
    /// A stop found while emitting points (an overlap beyond max_overlap_fraction), reported
    /// after the parallel pass so that the first one in pair order is the one named.
    struct BlowUp {
        bool hit = false;
        int particle = 0;
        double overlap = 0, radius = 0;
        int other = -1, wall = -1;
    };
    void contactForces();
    /// Pair list entry u: the particle list, then the wall list.
    Contact& contactAt(size_t u)
    {
        return u < contacts_.particle.size() ? contacts_.particle[u] : contacts_.wall[u - contacts_.particle.size()];
    }
    const Contact& contactAt(size_t u) const { return const_cast<World*>(this)->contactAt(u); }
    /// Pair-list entries [begin, end) into rows, carrying the springs by feature; returns how
    /// many points (0 on a blow-up). Apart contacts get their springs reset.
    size_t emitContactPoints(size_t begin, size_t end, ContactPointRow* rows, BlowUp& blow_up);
    /// Particle i's box in the tree: its outline's as turned in a world with polygons (the boxes
    /// of the bounding circles overlap far more often: 5.1 candidate pairs per touching pair of
    /// irregular hexagons), else its circle's.
    void treeBox(size_t i, Vec2& lo, Vec2& hi) const;
    /// A polygon's contact u through Box2D's manifold: 0 to 2 points.
    int emitManifoldPoints(size_t u, ContactPointRow* rows, BlowUp& blow_up);
    /// Contact u's bodies parted: its springs reset.
    void apart(Contact& c, size_t u)
    {
        if (energy_on_) {
            // The springs' energy goes with the contact, booked to the slider, so that it leaves
            // the elastic total with a matching loss: the spring + dashpot reset leaves the
            // tangential spring loaded by the dashpot's force right up to the parting.
            ContactEnergy parted;
            parted.sliding = partingEnergy(c, u);
            contact_energy_[u] = parted;
        }
        if (c.touching) {  // a contact apart since its last touch holds zeros already: not rewritten
            c.touching = c.sliding = false;
            c.xi[0] = c.xi[1] = c.f_n = c.f_t = 0.0;  // xi[1]: a disc pair's rolling spring too
            c.points = 0;
        }
    }
    /// Contact c's entry in the pair table: particle pairs, or particle-wall pairs.
    const PairLaw& pairLaw(const Contact& c, bool wall) const { return wall ? law_.pairs.pw[c.pair] : law_.pairs.pp[c.pair]; }
    /// The energy contact c's springs held when it parted (0 if it was not touching).
    double partingEnergy(const Contact& c, size_t u) const;
    /// The energy of contact c's springs whose feature its new manifold (the `count` rows from
    /// `rows`) no longer has: such a point's spring goes (a new feature starts unloaded,
    /// writeRow), so its energy is booked to the slider, as at a parting.
    double lostSpringEnergy(const Contact& c, bool wall, const ContactPointRow* rows, int count) const;
    /// Whether contact c is of two discs or of a disc and a wall (one point, and rolling resistance).
    bool discContact(const Contact& c, bool wall) const { return p_.isDisc(wall ? c.i : c.j) && (wall || p_.isDisc(c.i)); }
    /// The tangential spring of one of contact c's points, N/m: a polygon's point carries half
    /// the pair's (world_contacts.cpp).
    double pointTangentialStiffness(const Contact& c, bool wall) const;
    /// Records an overlap beyond the limit, for the report after the pass.
    void blowUp(BlowUp& out, const Contact& c, int first, int second, double overlap, double r_min) const;
    /// energy (null: not kept): each point's energy terms.
    template <bool kHertz>
    void evaluateContactPoints(ContactPointRow* rows, size_t count, ContactEnergy* energy) const;
    /// The points' forces summed per contact, with the contact's rolling resistance, and added to
    /// both bodies, or kept in results_ for a seam particle's sum (kSeams: more than one slice);
    /// with energy (the points' terms), the contact's into contact_energy_. The energy terms and
    /// the seams are compile-time choices: the one-thread loop without them is the benchmark's.
    /// seam_next: the slice's cursor into ContactSlices::seam_contacts, moved along.
    template <bool kEnergy, bool kSeams>
    void sumContactPoints(const ContactPointRow* rows, size_t count, const ContactEnergy* energy, size_t& seam_next);
    /// Ai et al.'s per-contact rolling models (constant torque, EPSD; the caller checks the law
    /// has one) for a disc j and a disc i (or a wall, i < 0): the torque on the first body; e
    /// (may be null) gets the rolling energy terms.
    double rollingResistance(Contact& c, int i, int j, double wall_omega, ContactEnergy* e) const;
    /// Ai et al.'s spring, dashpot and cap for contact c of disc j and disc i (or a wall, i < 0)
    /// under a normal force f_n.
    RollingContactParams rollingParams(const Contact& c, int i, int j, double f_n) const;
    /// Each slice's contacts (ContactSlices) in blocks: emitted, evaluated and summed.
    void contactSlice(size_t slice);
    /// The seam particles' force and torque: gravity plus their contacts' results, in pair-list
    /// order; share `share` of `shares` equal runs of them.
    void sumSeams(size_t share, size_t shares);
    void buildSlices();
    /// Whether particle p is a seam particle (ContactSlices::seam_bits).
    bool isSeam(size_t p) const { return isSeam(slices_.seam_bits.data(), p); }
    static bool isSeam(const uint64_t* bits, size_t p) { return (bits[p >> 6] >> (p & 63)) & 1; }
    void frameForces();
    /// The paper's cap on particle i's summed moment, by local pointer: a store to `locked` (a
    /// byte) may alias anything, and would make the compiler reload every array's address from
    /// the World at each particle. model none: no cap (another rolling law, or rolling none).
    struct RotationCap {
        RollingModel model = RollingModel::none;
        const int32_t* shape = nullptr;
        const double *mass = nullptr, *radius = nullptr;
        double alpha = 0, g = 0;
        double* torque = nullptr;
        uint8_t* locked = nullptr;
        double* cap_torque = nullptr;  ///< the torque before the cap, for the energy balance (null: not kept)
        void operator()(int64_t i) const
        {
            if (shape[i] >= 0) return;  // not a disc: the cap stands in for angularity; polygons have their own
            if (cap_torque) cap_torque[i] = torque[i];
            // rotationLimit(i), the same product in the same order, from the arrays it is made of.
            const RotationCapResult r = applyRotationCap(model, torque[i], alpha * mass[i] * g * radius[i]);
            torque[i] = r.torque;
            locked[i] = r.locked;
        }
    };
    RotationCap rotationCapPass();
    void rotationCap();
    /// Each particle's moment capped first (RotationCap), in the same pass.
    void kick();
    /// Reordering (world_reorder.cpp): particle new takes the state of particle order[new]
    /// (arrays and ids); returns the inverse map, old index -> new.
    std::vector<int32_t> permuteParticles(const std::vector<int32_t>& order);
    /// Sorts the particles along the curve, carrying the contact springs over (a fresh tree).
    void reorderAlongCurve();
    std::vector<int32_t> curveOrder() const;
    /// Refuses polygons when reordering is on (their contact features are not carried over).
    void checkReorder(const Particles& p) const;
    /// Energy balance (world_energy.cpp): the step's contact terms in pair-list order and the
    /// work of gravity and of the frame, with the half-step velocities; then the cap's share.
    void accountStep();
    void accountCap();
    /// The elastic energy now, from the last contact stage (no work or dissipation added).
    void accountElastic();
    double particleKinetic(size_t i) const;
    /// The particles with particles[i] != 0, or wall `wall`, leave: their kinetic energy and
    /// their contacts' elastic energy go to `removed`.
    void accountRemoved(const std::vector<uint8_t>& particles, int wall);
    void initContact(Contact& c, bool wall) const;
    void checkTimeStep();
    /// Refuses particles whose material is not in the law's list (or is the default wall's).
    void checkMaterials(const Particles& p) const;
    /// Rebuilds the tree and pair lists from scratch, then lays the saved springs back on.
    void rebuildPairs(const std::vector<Contact>& particle_history, const std::vector<WallContact>& wall_history);
    /// Stops the run: particle i overlaps particle `other` (or wall `wall` when other < 0).
    [[noreturn]] void overlapBlowUp(int i, double overlap, double r, int other, int wall) const;

    ContactLaw law_;
    TimeStepLimit limit_;
    double dt_ = 0;
    double max_overlap_fraction_;
    Vec2 gravity_;
    double cap_g_;  ///< g of the paper's cap alpha m g r: the given gravity's magnitude, kept while a tilt turns gravity_
    FrameMotion frame_;
    double locked_spin_ = 0;
    double time_s_ = 0;
    int64_t step_ = 0;

    Particles p_;
    std::vector<int32_t> ids_;  ///< particleIds()
    int reorder_every_ = 0;
    std::vector<WallDef> walls_;
    std::vector<WallState> wall_state_;

    Box2dBroadphase broadphase_;
    std::vector<int> particle_proxy_, wall_proxy_;
    std::vector<uint8_t> particle_moved_, wall_moved_;
    ContactList contacts_;
    int threads_ = 1;
    /// Below this much work a step stays on one thread even when threads > 1, in discs (a polygon
    /// counts kPolygonWork): a team's start and barriers cost about what a one-thread step of 2100
    /// discs or 350 polygons earns back (2 cores, report/speed-log.md); on a busy machine, far more.
    static constexpr size_t kParallelWork = 2500;
    static constexpr size_t kPolygonWork = 6;  ///< a polygon's step against a disc's, packed (1/0.17)
    size_t polygons_now_ = 0;  ///< polygons among the particles (rebuildPairs)
    bool parallel() const { return threads_ > 1 && p_.size() + (kPolygonWork - 1) * polygons_now_ >= kParallelWork; }
    /// The contact stage cut by particles (world_contacts.cpp): slice s owns a range of particles
    /// (as many contacts in each slice), and the pairs and wall contacts whose first particle is
    /// one of them (the lists are sorted by it), and adds their forces straight into its own
    /// particles in pair-list order, as one thread does. A particle that is the second body of a
    /// pair owned by an earlier slice is a seam particle: its contacts' results are kept, and
    /// summed for it after the slices, in pair-list order, so every sum is the one-thread sum.
    /// Rebuilt when the pair lists change; one slice (no seams) with one thread.
    struct ContactSlices {
        std::vector<size_t> particle_begin, pair_begin, wall_begin;  ///< per slice, then the ends
        /// Per particle, one bit: whether it is a seam particle (asked of the seam contacts'
        /// bodies, and by buildSlices).
        std::vector<uint64_t> seam_bits;
        std::vector<int32_t> seam_particles;         ///< in index order
        /// The contacts with a seam particle (pair-list entries u, ascending): theirs are the
        /// results kept, results_[rank].
        std::vector<uint32_t> seam_contacts;
        /// Each seam particle's entries in pair-list order (2 rank + 1: seam contact `rank` with
        /// it as the second body; 2 rank: as the first), from seam_start[k] to seam_start[k + 1].
        std::vector<int32_t> seam_start, seam_entries;
    };
    ContactSlices slices_;
    bool slices_dirty_ = true;
    /// Per seam contact (ContactSlices::seam_contacts): the force on the second body and the
    /// torques on both, and whether it touched (apart: all zero). Whether it touched is kept
    /// beside, not in, the 32 bytes: in them it would take 16 more.
    struct ContactResult {
        Vec2 force = Vec2::Zero();
        double torque_first = 0, torque_second = 0;
    };
    std::vector<ContactResult> results_;
    std::vector<uint8_t> results_touching_;
    std::vector<ContactPointStream> block_points_;  ///< per slice, reused from step to step
    std::vector<BlowUp> blow_ups_;                  ///< per slice: its pairs', then its walls' first
    std::unique_ptr<Box2dPolygons> polygons_;

    bool energy_on_ = false;
    EnergyBalance energy_;
    std::vector<ContactEnergy> contact_energy_;             ///< per pair-list entry, the last stage
    std::vector<std::vector<ContactEnergy>> block_energy_;  ///< per slice: the block's points
    std::vector<double> cap_torque_;                        ///< per particle: the torque before the cap
    std::vector<double> cap_loss_;                          ///< per particle: the cap's share this step
};

} // namespace oh
