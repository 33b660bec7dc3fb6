// The pair lists' memory (report/speed-log.md): a list that grows takes a quarter of headroom,
// not std::vector's doubling, and the new pairs are merged in without a second copy of the list.
// At 1M discs the lists are the largest item (2.5 pairs of 112 bytes per disc).
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <doctest/doctest.h>

#include "packing.h"
#include "run/process_status.h"
#include "world.h"

using namespace oh;

namespace {

World collapsingLattice()
{
    LatticeFillDef fill;
    fill.x_max_m = 0.2;
    fill.count = 300;
    WorldDef def;
    def.gravity_m_s2 = Vec2(0, -98.1);  // ten g: the lattice collapses in few steps, pairs form
    return World(def, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.2, 0.45, false));
}

template <class Record>
bool strictlySorted(const std::vector<Record>& list)
{
    for (size_t k = 1; k < list.size(); ++k)
        if (!(list[k - 1].i < list[k].i || (list[k - 1].i == list[k].i && list[k - 1].j < list[k].j))) return false;
    return true;
}

} // namespace

TEST_CASE("contact memory: a fresh world's pair lists hold their pairs and a quarter more, no doubling")
{
    const World w = collapsingLattice();
    const auto check = [](const auto& list) {
        REQUIRE(list.size() > 10);
        CHECK(list.capacity() == list.size() + list.size() / 4);
        CHECK(strictlySorted(list));
    };
    check(w.contacts().particle);
    check(w.contacts().wall);
}

TEST_CASE("contact memory: after the lattice collapses the lists stay within 1.5 times their size")
{
    World w = collapsingLattice();
    const size_t at_start = w.contacts().particle.size();
    w.advanceTo(0.05);
    const std::vector<Contact>& list = w.contacts().particle;
    REQUIRE(list.size() > 2 * at_start);  // the lists grew step by step, past their first headroom
    CHECK(double(list.capacity()) <= 1.5 * double(list.size()));
    CHECK(strictlySorted(list));
    CHECK(strictlySorted(w.contacts().wall));
}

TEST_CASE("adding particles keeps the springs of the contacts already there")
{
    // A layer poured onto a settled bed must not reset the bed's tangential and rolling springs
    // (the lists used to be emptied before their history was read back).
    World w = collapsingLattice();
    w.advanceTo(0.05);
    const std::vector<Contact> before = w.contacts().particle;
    const std::vector<WallContact> before_wall = w.contacts().wall;
    size_t loaded = 0;
    for (const Contact& c : before) loaded += c.xi[0] != 0.0;
    REQUIRE(loaded > 10);
    Particles far;
    far.addDisc(Vec2(0.1, 0.44), 0.004, 2500.0, Body::disc);  // far above the bed: touches nobody
    w.addParticles(far);
    const auto kept = [](const auto& old, const auto& now) {
        REQUIRE(now.size() >= old.size());
        size_t k = 0;
        for (const Contact& c : old) {
            if (!c.touching) continue;  // a pair apart has no springs to keep
            while (k < now.size() && (now[k].i < c.i || (now[k].i == c.i && now[k].j < c.j))) ++k;
            REQUIRE(k < now.size());
            INFO("pair " << c.i << "," << c.j);
            REQUIRE((now[k].i == c.i && now[k].j == c.j));  // a touching pair stays in the lists
            CHECK(now[k].xi[0] == c.xi[0]);
            CHECK(now[k].xi[1] == c.xi[1]);
        }
    };
    kept(before, w.contacts().particle);
    kept(before_wall, w.contacts().wall);
}

#ifdef __GLIBC__
TEST_CASE("contact memory: a large world built leaves no freed megabytes resident in the heap")
{
    // The tree's doubling and the fresh-pair scratch freed blocks that glibc kept resident in its
    // heap (it raises its mmap threshold as big blocks are freed): 45 bytes a disc at 1M, for the
    // whole run. World::rebuildPairs hands them back, so a trim here finds nothing left to give.
    LatticeFillDef fill;
    fill.x_max_m = 8.0;
    fill.y_max_m = 2.0;
    fill.count = 140000;
    const World w(WorldDef{}, latticeFill(fill, SizeDistributionDef{}), boxWalls(8.0, 2.0, false));
    REQUIRE(w.contacts().particle.size() > 100000);
    const double before = processStatusBytes("VmRSS:");
    malloc_trim(0);
    const double released = before - processStatusBytes("VmRSS:");
    CAPTURE(before);
    CHECK(released < 5e5);  // without the World's trim: 6 MB
}
#endif
