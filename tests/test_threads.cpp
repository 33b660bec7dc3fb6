// Threads change the speed, never the numbers: a pouring mixture of discs and hexagons (pairs
// forming and parting, two-point manifolds, wall contacts, the epsd rolling springs) stepped
// with one, two and three threads ends in the same state, bit for bit. One thread scatters the
// forces directly; more threads cut the particles into slices, and sum the seam particles (where
// slices meet) after them: the test also holds the two paths equal.
#include <cstring>
#include <vector>
#include <doctest/doctest.h>

#include "errors.h"
#include "packing.h"
#include "polygon_shape.h"
#include "random.h"
#include "world.h"

using namespace oh;

namespace {

World pouringMixture(int threads, const std::string& rolling, int count, double x_max_m, double t_s)
{
    LatticeFillDef fill;
    fill.x_max_m = x_max_m;
    fill.y_max_m = 0.45;
    fill.count = count;
    SizeDistributionDef sizes;
    sizes.r_min_m *= 1.45, sizes.r_max_m *= 1.45;  // room for the hexagons' corners
    const Particles sites = latticeFill(fill, sizes);
    Particles p;
    Rng rng(5);
    for (size_t i = 0; i < sites.size(); ++i) {
        const double r = sites.radius[i] / 1.45;
        if (i % 3 == 0) p.addPolygon(sites.pos[i], regularPolygon(6, r, 2 * M_PI * rng.uniform()), 3000);
        else p.addDisc(sites.pos[i], r, 3000);
    }
    WorldDef def;
    def.threads = threads;
    def.energy_balance = true;
    def.gravity_m_s2 = Vec2(0, -98.1);  // ten g: the lattice collapses in few steps
    def.contact.rolling = rolling;
    World w(def, std::move(p), boxWalls(x_max_m, 0.45, false));
    w.advanceTo(t_s);  // the packing lands and collapses: contacts form and part
    return w;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

void checkSameRun(const World& one, const World& many)
{
    CHECK(sameBits(one.particles().pos, many.particles().pos));
    CHECK(sameBits(one.particles().vel, many.particles().vel));
    CHECK(sameBits(one.particles().omega, many.particles().omega));
    CHECK(sameBits(one.particles().force, many.particles().force));
    CHECK(sameBits(one.particles().torque, many.particles().torque));
    CHECK(sameBits(one.particles().contact_count, many.particles().contact_count));
    CHECK(std::memcmp(&one.energyBalance(), &many.energyBalance(), sizeof(EnergyBalance)) == 0);
    REQUIRE(one.contacts().particle.size() == many.contacts().particle.size());
    for (size_t n = 0; n < one.contacts().particle.size(); ++n) {
        const Contact &a = one.contacts().particle[n], &b = many.contacts().particle[n];
        REQUIRE(std::memcmp(a.xi, b.xi, sizeof a.xi) == 0);
    }
}

TEST_CASE("threads: the slices and their seams add what one slice adds, in the same order")
{
    // 90 particles: below World::kParallelWork, so two threads' slices run on one thread.
    for (const std::string rolling : {"paper_reduced", "epsd"}) {
        CAPTURE(rolling);
        const World one = pouringMixture(1, rolling, 90, 0.1, 0.05);
        REQUIRE(one.contacts().touchingCount() > 40);
        checkSameRun(one, pouringMixture(2, rolling, 90, 0.1, 0.05));
    }
}

TEST_CASE("one, two and three threads give the same run bit for bit")
{
    // 733 discs and 367 hexagons: 2935 discs' work, above World::kParallelWork, so the threads run.
    const World one = pouringMixture(1, "epsd", 1100, 0.6, 0.06);
    REQUIRE(one.contacts().touchingCount() > 200);
    for (int threads : {2, 3}) {
        CAPTURE(threads);
        checkSameRun(one, pouringMixture(threads, "epsd", 1100, 0.6, 0.06));
    }
}

TEST_CASE("threads: a step goes on the threads from 2500 discs' work, a polygon counting 6")
{
    // A team's barriers cost about a one-thread step of 2100 discs on 2 cores (report/speed-log.md).
    const auto stageThreads = [](int discs, int hexagons) {
        Particles p;
        for (int k = 0; k < discs + hexagons; ++k) {
            const Vec2 at(0.01 * (k % 100) + 0.005, 0.01 * (k / 100) + 0.005);
            k < discs ? p.addDisc(at, 0.004, 3000) : p.addPolygon(at, regularPolygon(6, 0.004, 0.0), 3000);
        }
        WorldDef def;
        def.threads = 2;
        return World(def, std::move(p), {}).stageThreads();
    };
    CHECK(stageThreads(1000, 0) == 1);
    CHECK(stageThreads(2499, 0) == 1);
    CHECK(stageThreads(2500, 0) == 2);
    CHECK(stageThreads(0, 416) == 1);  // 2496
    CHECK(stageThreads(0, 417) == 2);  // 2502
    CHECK(stageThreads(1900, 100) == 2);  // 2500
    CHECK(stageThreads(1900, 99) == 1);
}

TEST_CASE("threads: out of range is refused")
{
    Particles p;
    p.addDisc(Vec2(0.05, 0.05), 0.004, 3000);
    WorldDef def;
    def.threads = -1;
    CHECK_THROWS_WITH(World(def, p, boxWalls(0.1, 0.3, false)),
                      doctest::Contains("threads = -1: out of range (allowed: 0 = all cores, or 1 to 1024)"));
}

TEST_CASE("threads: a blow-up names the first particle gone non-finite, with one thread or two")
{
    // 2600 discs (above World::kParallelWork) on a 10 mm grid: the first 1300 apart, the rest
    // touching their neighbours, so that the two threads' slices (as many contacts each) meet near
    // 1950. Three spin non-finite, two in the first slice and apart (a spin, not a velocity: a
    // non-finite position would reach its neighbours through the broadphase). The lower index is
    // named, whichever thread finds its own first.
    Particles p;
    for (int k = 0; k < 2600; ++k) p.addDisc(Vec2(0.01 * (k % 40) + 0.005, 0.01 * (k / 40) + 0.005), k < 1300 ? 0.004 : 0.00502, 3000);
    p.omega[2300] = INFINITY;
    p.omega[400] = -INFINITY;
    p.omega[150] = std::nan("");
    for (int threads : {1, 2}) {
        CAPTURE(threads);
        WorldDef def;
        def.threads = threads;
        def.contact.rolling = "none";  // the paper's cap would hold a still particle at zero spin
        World w(def, p, {});
        CHECK_THROWS_WITH_AS(w.step(), doctest::Contains("particle 150 has a non-finite"), SimulationError);
    }
}
