// A loading rig (as MercuryDPM's): one contact, particle-particle or particle-wall, driven by a
// prescribed motion through loading, sliding, rolling and unloading. World::computeForces()
// evaluates the stage on the prescribed state; every force and moment is compared, step by step,
// with the formulas of the sub-models, evaluated here independently of the code under test.
#include <doctest/doctest.h>

#include <cmath>

#include "contact_law/restitution.h"
#include "world.h"

using namespace oh;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-10;  // relative: the rig repeats the code's arithmetic in another order

bool near(double a, double b) { return std::abs(a - b) <= kTol * std::max({std::abs(a), std::abs(b), 1e-300}); }
/// Near, for values that may be zero: the tolerance is relative to `scale`.
bool nearOn(double scale, double a, double b) { return std::abs(a - b) <= kTol * std::max(std::abs(b), scale); }

/// Body 0 ("i") at the origin and body 1 ("j") on +x, or one disc ("j", index 0) above a floor.
struct Rig {
    bool wall;
    double r_i, r_j, m_i, m_j;
    World w;

    Rig(const WorldDef& def, bool against_wall, double ri, double rj)
        : wall(against_wall), r_i(ri), r_j(rj), w(make(def, against_wall, ri, rj))
    {
        const double rho = def.material.density_kg_m3;
        m_i = rho * kPi * ri * ri;
        m_j = rho * kPi * rj * rj;
    }

    static World make(const WorldDef& def, bool against_wall, double ri, double rj)
    {
        Particles p;
        std::vector<WallDef> walls;
        if (against_wall) {
            p.addDisc(Vec2(0.0, rj + 1e-3), rj, def.material.density_kg_m3);
            walls.push_back({"floor", Vec2(-1.0, 0.0), Vec2(1.0, 0.0), {}});
        } else {
            p.addDisc(Vec2(0.0, 0.0), ri, def.material.density_kg_m3);
            p.addDisc(Vec2(ri + rj + 1e-3, 0.0), rj, def.material.density_kg_m3);
        }
        return World(def, std::move(p), std::move(walls));
    }

    int j() const { return wall ? 0 : 1; }
    /// The unit normal from i (or the floor) to j.
    Vec2 n() const { return wall ? Vec2(0, 1) : Vec2(1, 0); }
    Vec2 t() const { return perp(n()); }

    /// Places j at overlap d with i (or the floor), with the given velocities of j and spins.
    void set(double d, const Vec2& v_j, double omega_i, double omega_j)
    {
        Particles& p = w.particles();
        p.pos[j()] = (wall ? r_j - d : r_i + r_j - d) * n();  // i, or the floor, at the origin
        p.vel[j()] = v_j;
        p.omega[j()] = omega_j;
        if (!wall) {
            p.pos[0] = Vec2::Zero();
            p.vel[0] = Vec2::Zero();
            p.omega[0] = omega_i;
        }
        w.computeForces();
    }

    const Contact& contact() const { return wall ? w.contacts().wall.at(0) : w.contacts().particle.at(0); }
};

/// What the rig expects of one contact from the formulas, independent of World's code.
struct Expected {
    double k_n, c_n, k_t, c_t, mu;
};

Expected expected(const WorldDef& def, const Rig& rig)
{
    const auto& c = def.contact;
    const double e = def.material.youngs_modulus_pa, nu = def.material.poisson_ratio;
    double k_n;
    if (c.normal == "hooke") k_n = *c.normal_stiffness_n_m;
    else k_n = kPi / 4 * (rig.wall ? e / (1 - nu * nu) : e / (2 * (1 - nu * nu)));  // rigid wall
    const double m_eff = rig.wall ? rig.m_j : rig.m_i * rig.m_j / (rig.m_i + rig.m_j);
    double zeta = c.damping_ratio, zeta_t = c.tangential_damping_ratio;
    if (c.damping == "restitution") zeta = dampingRatioForRestitution(c.restitution);
    if (c.damping == "none") zeta = zeta_t = 0;
    const double kappa = c.stiffness_ratio ? *c.stiffness_ratio : 2 * (1 - nu) / (2 - nu);
    const double k_t = kappa * k_n;
    const double phi = (rig.wall ? c.friction_wall_deg : c.friction_particle_deg) * kPi / 180;
    return {k_n, 2 * zeta * std::sqrt(m_eff * k_n), k_t, 2 * zeta_t * std::sqrt(m_eff * k_t), std::tan(phi)};
}

WorldDef weightless()
{
    WorldDef def;
    def.gravity_m_s2 = Vec2::Zero();
    def.contact.rolling = "none";
    return def;
}

/// Loading at a constant approach speed: f_n = K_n d + C_n v on j along n, the opposite on i.
void checkLoading(const WorldDef& def, Rig& rig)
{
    const Expected x = expected(def, rig);
    const double v = 0.02, dt = rig.w.timeStep();
    for (int k = 1; k <= 20; ++k) {
        const double d = k * v * dt;
        rig.set(d, -v * rig.n(), 0, 0);
        const double f_n = x.k_n * d + x.c_n * v;
        CHECK(near(rig.contact().f_n, f_n));
        CHECK(near(rig.w.particles().force[rig.j()].dot(rig.n()), f_n));
        if (!rig.wall) CHECK(near(rig.w.particles().force[0].dot(rig.n()), -f_n));
        CHECK(rig.w.particles().torque[rig.j()] == 0.0);
        CHECK(rig.w.particles().contact_count[rig.j()] == 1);
    }
}

/// Sliding at a constant overlap: the Voigt element until mu f_n, then the slider, with the
/// spring reset of the chosen reading; the tangential force turns both bodies.
void checkSliding(const WorldDef& def, Rig& rig)
{
    const Expected x = expected(def, rig);
    const bool friction = def.contact.tangential != "none";
    const bool dashpot_reset = def.contact.slip_reset == "spring_dashpot";
    const double d = 2e-5, v_t = 0.01, dt = rig.w.timeStep();
    const double f_n = x.k_n * d, f_max = x.mu * f_n;
    double xi = 0;
    bool slid = false;
    for (int k = 0; k < 400; ++k) {
        rig.set(d, v_t * rig.t(), 0, 0);
        double f_t = 0;
        if (friction) {
            xi += v_t * dt;
            f_t = -x.k_t * xi - x.c_t * v_t;
            if (std::abs(f_t) > f_max) {
                f_t = std::copysign(f_max, f_t);
                xi = dashpot_reset ? -(f_t + x.c_t * v_t) / x.k_t : -f_t / x.k_t;
                slid = true;
            }
        }
        CHECK(near(rig.contact().f_n, f_n));
        CHECK(near(rig.contact().f_t, f_t));
        CHECK(near(rig.contact().xi[0], xi));
        CHECK(rig.contact().sliding == (friction && std::abs(f_t) >= f_max * (1 - 1e-12)));
        CHECK(near(rig.w.particles().force[rig.j()].dot(rig.t()), f_t));
        // The contact point sits mid-overlap: lever r_j - d/2 from j, r_i - d/2 from i.
        CHECK(near(rig.w.particles().torque[rig.j()], -(rig.r_j - 0.5 * d) * f_t));
        if (!rig.wall) CHECK(near(rig.w.particles().torque[0], -(rig.r_i - 0.5 * d) * f_t));
    }
    CHECK(slid == friction);
}

/// Unloading: separating fast, the dashpot would pull; the force stays >= 0 (no tension). Once
/// apart, every force and spring is zero.
void checkUnloading(const WorldDef& def, Rig& rig)
{
    const Expected x = expected(def, rig);
    rig.set(1e-5, 0.01 * rig.t(), 0, 0);  // loads the tangential spring
    const double d = 1e-6, v = 0.5;
    rig.set(d, v * rig.n(), 0, 0);
    CHECK(near(rig.contact().f_n, std::max(0.0, x.k_n * d - x.c_n * v)));
    rig.set(-1e-6, Vec2::Zero(), 0, 0);
    CHECK_FALSE(rig.contact().touching);
    CHECK(rig.contact().f_n == 0.0);
    CHECK(rig.contact().xi[0] == 0.0);
    CHECK(rig.contact().theta_r() == 0.0);
    CHECK(rig.w.particles().force[rig.j()].norm() == 0.0);
    CHECK(rig.w.particles().contact_count[rig.j()] == 0);
}

/// Rolling without slip at the contact (omega_i R_i' = -omega_j R_j' about the contact point),
/// so only the rolling slot acts: Ai et al. (2011) types A and C, term by term.
void checkRolling(const WorldDef& def, Rig& rig)
{
    const Expected x = expected(def, rig);
    const auto& c = def.contact;
    const double d = 2e-5, dt = rig.w.timeStep(), f_n = x.k_n * d;
    const double lever_i = rig.r_i - 0.5 * d, lever_j = rig.r_j - 0.5 * d;
    const double omega_j = 2.0, omega_i = rig.wall ? 0.0 : -omega_j * lever_j / lever_i;
    // Rolling radius and inertia about the contact: the pair's, or the disc's alone on a wall.
    const double r_r = rig.wall ? rig.r_j : rig.r_i * rig.r_j / (rig.r_i + rig.r_j);
    const double ic_i = 1.5 * rig.m_i * rig.r_i * rig.r_i, ic_j = 1.5 * rig.m_j * rig.r_j * rig.r_j;
    const double i_r = rig.wall ? ic_j : ic_i * ic_j / (ic_i + ic_j);
    const double m_max = c.rolling_friction * r_r * f_n;
    const double k_r = 2.25 * x.k_n * c.rolling_friction * c.rolling_friction * r_r * r_r;
    const double c_r = c.rolling_damping_ratio * 2 * std::sqrt(i_r * k_r);
    const double omega_rel = omega_i - omega_j;  // first body minus second
    double theta = 0;
    bool reached = false;
    for (int k = 0; k < 3000; ++k) {
        rig.set(d, rig.wall ? Vec2(lever_j * omega_j * rig.t()) : Vec2::Zero(), omega_i, omega_j);
        double m_first = 0;  // rolling torque on the first body (i, or the floor)
        if (c.rolling == "constant_torque") {
            m_first = -std::copysign(m_max, omega_rel);
        } else if (c.rolling == "epsd") {
            theta += omega_rel * dt;
            m_first = -k_r * theta - c_r * omega_rel;
            if (std::abs(k_r * theta) > m_max) {
                const double lim = std::copysign(m_max, -k_r * theta);
                theta = -lim / k_r;
                m_first = lim - c.rolling_limit_damping * c_r * omega_rel;
                reached = true;
            }
        }
        CHECK(std::abs(rig.contact().f_t) < 1e-9 * f_n);  // no slip: no tangential force
        CHECK(near(rig.contact().theta_r(), theta));
        const double scale = f_n * rig.r_j * 1e-3;  // the type A torque at mu_r = 1e-3
        CHECK(nearOn(scale, rig.w.particles().torque[rig.j()], -m_first));
        if (!rig.wall) CHECK(nearOn(scale, rig.w.particles().torque[0], m_first));
    }
    if (c.rolling == "epsd") CHECK(reached);
}

void allPhases(const WorldDef& def)
{
    for (bool wall : {false, true}) {
        CAPTURE(wall);
        { Rig rig(def, wall, 3e-3, 5e-3); checkLoading(def, rig); }
        { Rig rig(def, wall, 3e-3, 5e-3); checkSliding(def, rig); }
        { Rig rig(def, wall, 3e-3, 5e-3); checkUnloading(def, rig); }
        { Rig rig(def, wall, 3e-3, 5e-3); checkRolling(def, rig); }
    }
}

} // namespace

TEST_CASE("loading rig: the default law (hertz_line, ratio, linear_history, spring reset)")
{
    allPhases(weightless());
}

TEST_CASE("loading rig: hooke normal with a given stiffness")
{
    WorldDef def = weightless();
    def.contact.normal = "hooke";
    def.contact.normal_stiffness_n_m = 3e6;
    allPhases(def);
}

TEST_CASE("loading rig: damping by restitution, none, and a tangential ratio below critical")
{
    WorldDef def = weightless();
    def.contact.damping = "restitution";
    def.contact.restitution = 0.4;
    def.contact.tangential_damping_ratio = 0.3;
    allPhases(def);
    def.contact.damping = "none";
    allPhases(def);
}

TEST_CASE("loading rig: spring+dashpot slip reset, a given K_t/K_n, other friction angles")
{
    WorldDef def = weightless();
    def.contact.slip_reset = "spring_dashpot";
    def.contact.stiffness_ratio = 0.385;
    def.contact.friction_particle_deg = 20;
    def.contact.friction_wall_deg = 12;
    allPhases(def);
}

TEST_CASE("loading rig: no tangential slot")
{
    WorldDef def = weightless();
    def.contact.tangential = "none";
    allPhases(def);
}

TEST_CASE("loading rig: Ai et al. rolling, type A (constant torque) and type C (epsd, f = 0 and 1)")
{
    WorldDef def = weightless();
    def.contact.rolling_friction = 0.2;
    def.contact.rolling = "constant_torque";
    allPhases(def);
    def.contact.rolling = "epsd";
    def.contact.rolling_damping_ratio = 0.3;
    allPhases(def);
    def.contact.rolling_limit_damping = 1.0;
    allPhases(def);
}

TEST_CASE("loading rig: the paper's cap holds a disc whose summed moment is under alpha m g r")
{
    // With gravity, on the floor: the tangential force gives a moment; under the cap the disc is
    // locked and its torque is zero; above it the reduced reading leaves M - M_lim, the literal M.
    for (const char* model : {"paper_reduced", "paper_literal"}) {
        CAPTURE(model);
        for (double alpha : {50.0, 0.5}) {
            WorldDef def;
            def.contact.rolling = model;
            def.contact.rolling_limit_mgr = alpha;
            Rig rig(def, true, 3e-3, 5e-3);
            rig.set(2e-5, 0.01 * rig.t(), 0, 0);
            const double f_t = rig.contact().f_t;
            const double moment = -(rig.r_j - 1e-5) * f_t;
            const double m_lim = alpha * rig.m_j * 9.81 * rig.r_j;
            const auto& p = rig.w.particles();
            CAPTURE(moment);
            CAPTURE(m_lim);
            CAPTURE(p.torque[0]);
            if (std::abs(moment) <= m_lim) {
                CHECK(p.locked[0] == 1);
                CHECK(p.torque[0] == 0.0);
            } else {
                CHECK(p.locked[0] == 0);
                const double left = std::string(model) == "paper_literal" ? moment : moment - std::copysign(m_lim, moment);
                CHECK(near(p.torque[0], left));
            }
        }
    }
}
