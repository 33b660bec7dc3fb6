#pragma once
// The candidate pairs and their per-contact history. A pair exists while the two fat AABBs
// overlap in the broadphase; its springs (tangential xi, rolling theta_r()) live as long as the
// bodies touch and reset to zero when they part.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "box2d_broadphase.h"
#include "polygon_shape.h"
#include "vec2.h"

namespace oh {

struct Contact {
    int32_t i;          ///< particle
    int32_t j;          ///< particle (i < j) in the particle list, wall index in the wall list
    double root_m = 0;  ///< sqrt of the pair's reduced mass, sqrt(kg/m): its dashpots are PairLaw's per root m times this
    /// Tangential spring displacement per manifold point, m. A disc pair or a disc on a wall, the
    /// only contacts with rolling resistance, has one point: its second slot is its rolling spring.
    double xi[2] = {0, 0};
    // The small fields share one 8-byte slot (no padding, which checkpoints would write as bytes).
    uint16_t pair = 0;            ///< entry of the law's pair table (PairTable pp or pw), set with root_m
    uint8_t points = 0;           ///< manifold points in the last step (0: apart)
    bool touching = false;
    bool sliding = false;
    uint8_t axis = 0;             ///< polygon pairs: the last separating face or best faces (collidePolygons' hint), 0 none
    uint8_t feature[2] = {0, 0};  ///< each point's contact feature (polygons; compactFeature), to carry xi
    // What the last step computed, for sensors and output:
    double f_n = 0;     ///< normal force, N/m (>= 0), summed over the manifold points
    double f_t = 0;     ///< tangential force on body j (on the particle for walls), N/m

    /// The rolling spring rotation (epsd), rad: of discs only (see xi).
    double& theta_r() { return xi[1]; }
    double theta_r() const { return xi[1]; }
};
static_assert(sizeof(Contact) == 56, "Contact has padding");

/// A particle-wall contact also keeps where and along what it pushed, for the wall sensors and
/// the output. A particle pair does not: nothing reads it, and at a million discs the two
/// vectors were 85 of the 556 bytes a particle (report/speed-log.md).
struct WallContact : Contact {
    uint64_t zero = 0;          ///< where padding would be (Vec2 is 16-byte aligned), held at 0: checkpoints write bytes
    Vec2 normal = Vec2::Zero(); ///< from the wall towards the particle
    Vec2 point = Vec2::Zero();  ///< m; for two points, where the resultant normal force acts
};
static_assert(sizeof(WallContact) == 96, "WallContact has padding");

/// Box2D's contact feature key (indexA | indexB << 8 | typeA << 16 | typeB << 24) in a byte:
/// vertex indices below 8 (b2_maxPolygonVertices, kMaxPolygonVertices) and types 0 or 1, so no
/// two features share a byte. A point's feature is only compared, to carry its spring over.
inline uint8_t compactFeature(uint32_t key)
{
    return uint8_t((key & 7u) | (key >> 8 & 7u) << 3 | (key >> 16 & 1u) << 6 | (key >> 24 & 1u) << 7);
}
static_assert(kMaxPolygonVertices <= 8, "compactFeature keeps 3 bits of a vertex index");

class ContactList {
public:
    std::vector<Contact> particle; ///< particle-particle pairs
    std::vector<WallContact> wall; ///< particle-wall pairs

    /// Drops pairs whose fat AABBs parted and adds new ones, looking only at bodies that the
    /// broadphase reinserted. particle_proxy / wall_proxy map bodies to proxies (-1: not in the
    /// tree). init(Contact&) fills the pair's constants. Returns whether a pair was added or dropped.
    template <class Init>
    bool update(const Box2dBroadphase& bp, const std::vector<int>& particle_proxy,
                const std::vector<int>& wall_proxy, const std::vector<uint8_t>& particle_moved,
                const std::vector<uint8_t>& wall_moved, Init&& init);

    /// Copies the springs (xi, theta_r()) and last forces of saved touching contacts onto the
    /// matching pairs of this list (both sorted by (i, j)). Throws if one has no match.
    void restoreHistory(const std::vector<Contact>& saved_particle, const std::vector<WallContact>& saved_wall);

    /// Forgets every pair with wall w (the wall was removed).
    void dropWall(int w);

    /// The particles were renumbered: particle p is now new_index[p]. Each pair keeps its springs
    /// (turned over where its two particles swap places) and the lists are sorted again.
    void renumber(const std::vector<int32_t>& new_index);

    size_t touchingCount() const;

private:
    /// A new pair before its Contact is made: 8 bytes to collect and sort instead of 56.
    struct PairKey {
        int32_t i, j;
    };
    /// Keeps each list sorted by (i, j): the order of the force sums then depends only on the
    /// state, not on the tree's history, so a run resumed from a checkpoint (fresh tree) adds
    /// forces in the same order and reproduces the uninterrupted run bit for bit.
    /// Adds the fresh pairs (unsorted, none already listed) to the sorted list, each made with
    /// init(c, wall), in one pass from the back: no second copy of the list. A list that must
    /// grow gets a quarter of headroom, not std::vector's doubling (fresh pages of the headroom
    /// cost no memory until pairs fill them).
    template <class Record, class Init>
    static void mergeFresh(std::vector<Record>& list, std::vector<PairKey>& fresh, bool wall, Init& init);
    static bool byPair(const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }
    /// Whether the sorted list holds the pair (i, j): a binary search, no per-pair index to keep.
    template <class Record>
    static bool holds(const std::vector<Record>& list, int32_t i, int32_t j)
    {
        Record probe;
        probe.i = i, probe.j = j;
        return std::binary_search(list.begin(), list.end(), probe, byPair);
    }
};

template <class Init>
bool ContactList::update(const Box2dBroadphase& bp, const std::vector<int>& particle_proxy,
                         const std::vector<int>& wall_proxy,
                         const std::vector<uint8_t>& particle_moved,
                         const std::vector<uint8_t>& wall_moved, Init&& init)
{
    // Stale pairs: only a reinserted body can have parted from a partner. Order is kept, so the
    // force sums run in the same order on every run (reproducibility).
    bool changed = false;
    auto prune = [&](auto& list, bool with_wall) {
        size_t out = 0;
        for (size_t k = 0; k < list.size(); ++k) {
            const auto& c = list[k];
            const bool moved = particle_moved[c.i] || (with_wall ? wall_moved[c.j] : particle_moved[c.j]);
            const int pj = with_wall ? wall_proxy[c.j] : particle_proxy[c.j];
            if (moved && !bp.fatOverlap(particle_proxy[c.i], pj)) continue;
            if (out != k) list[out] = c;  // a 56- or 96-byte record: not copied onto itself
            ++out;
        }
        changed |= out != list.size();
        list.resize(out);
    };
    prune(particle, false);
    prune(wall, true);

    // New pairs: an overlap of two reinserted bodies is seen from both; it is taken from the one
    // visited first (particles in order, then walls), and one already listed is left alone.
    std::vector<PairKey> fresh_particle, fresh_wall;
    auto moved = [&](BodyRef b) { return isWall(b) ? wall_moved[size_t(wallIndex(b))] != 0 : particle_moved[size_t(b)] != 0; };
    auto visitedBefore = [](BodyRef other, BodyRef self) { return !isWall(other) && (isWall(self) || other < self); };
    auto addPairs = [&](BodyRef self, int proxy) {
        bp.forEachOverlap(proxy, [&](BodyRef other) {
            if (isWall(self) && isWall(other)) return;
            if (moved(other) && visitedBefore(other, self)) return;
            BodyRef a = self, b = other;
            if (isWall(a) || (!isWall(b) && b < a)) std::swap(a, b);
            const PairKey key{a, isWall(b) ? wallIndex(b) : b};
            if (isWall(b) ? holds(wall, key.i, key.j) : holds(particle, key.i, key.j)) return;
            (isWall(b) ? fresh_wall : fresh_particle).push_back(key);
        });
    };
    for (size_t p = 0; p < particle_moved.size(); ++p)
        if (particle_moved[p]) addPairs(BodyRef(p), particle_proxy[p]);
    for (size_t w = 0; w < wall_moved.size(); ++w)
        if (wall_moved[w] && wall_proxy[w] >= 0) addPairs(wallRef(int(w)), wall_proxy[w]);
    changed |= !fresh_particle.empty() || !fresh_wall.empty();
    mergeFresh(particle, fresh_particle, false, init);
    mergeFresh(wall, fresh_wall, true, init);
    return changed;
}

template <class Record, class Init>
void ContactList::mergeFresh(std::vector<Record>& list, std::vector<PairKey>& fresh, bool wall, Init& init)
{
    if (fresh.empty()) return;
    const auto keyLess = [](const PairKey& a, const PairKey& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; };
    std::sort(fresh.begin(), fresh.end(), keyLess);
    size_t old = list.size(), k = fresh.size();
    const size_t total = old + k;
    if (total > list.capacity()) list.reserve(total + total / 4);
    list.resize(total);
    // The keys are distinct and none is listed, so the merged order is the one sorted order.
    for (size_t out = total; k > 0;) {
        const PairKey& key = fresh[k - 1];
        if (old > 0 && (list[old - 1].i > key.i || (list[old - 1].i == key.i && list[old - 1].j > key.j))) {
            list[--out] = list[--old];
            continue;
        }
        Record c;
        c.i = key.i, c.j = key.j;
        init(static_cast<Contact&>(c), wall);
        list[--out] = c;
        --k;
    }
}

} // namespace oh
