#pragma once
// Candidate pairs from Box2D's dynamic AABB tree (b2DynamicTree, Box2D 2.4.1).
//
// Why the scaling: Box2D 2.4 compiles its constants in (b2_aabbExtension = 0.1 length units). In
// metres a 3 mm disc's fat AABB would be 200 mm wide and the tree would filter nothing, so this
// adapter works in its own length unit, chosen so the fixed margin is a set fraction of the
// smallest radius. Only AABBs cross into Box2D, in float; every position stays double outside.
//
// A body is reinserted only when it leaves its fat AABB; only then can a pair appear or vanish,
// so the contact lists consult the tree only for bodies that moved (see contact_list.h).
//
// The tree lives behind a pointer to an incomplete type, so that Box2D's headers stay inside
// adapters/*.cpp: no header outside adapters/ sees Box2D, through this one or world.h.
#include <cstdint>
#include <memory>
#include <type_traits>
#include <string>
#include <vector>

#include "vec2.h"

namespace oh {

/// The version of the Box2D package built against ("2.4.1").
std::string box2dVersion();

/// An axis-aligned box, m.
struct BodyBox {
    double lo_x, lo_y, hi_x, hi_y;
    Vec2 lo() const { return Vec2(lo_x, lo_y); }
    Vec2 hi() const { return Vec2(hi_x, hi_y); }
};

/// A body in the tree: a particle index (>= 0) or a wall, stored as -(wall index + 1).
using BodyRef = int32_t;
inline BodyRef wallRef(int wall) { return -(wall + 1); }
inline bool isWall(BodyRef r) { return r < 0; }
inline int wallIndex(BodyRef r) { return -r - 1; }

class Box2dBroadphase {
public:
    /// skin_m: the fat-AABB margin in metres that Box2D's fixed b2_aabbExtension is made to mean.
    explicit Box2dBroadphase(double skin_m);
    ~Box2dBroadphase();
    Box2dBroadphase(Box2dBroadphase&&) noexcept;
    Box2dBroadphase& operator=(Box2dBroadphase&&) noexcept;

    /// Inserts a body with the tight box [lo, hi] (m); returns its proxy id.
    int add(BodyRef body, const Vec2& lo, const Vec2& hi);
    /// Updates the body's box; true when the tree reinserted it (it left its fat AABB).
    bool move(int proxy, const Vec2& lo, const Vec2& hi, const Vec2& displacement);
    /// Whether move() with these arguments would reinsert the body: Box2D's own test, read only,
    /// so that every body can be tested on all threads and only those that left are moved.
    bool leaves(int proxy, const Vec2& lo, const Vec2& hi, const Vec2& displacement) const;
    /// leaves() for the particles [begin, end) of arrays indexed by particle (particle i is
    /// body i), each boxed by its circle (centre pos[i], radius[i]), in a world of discs,
    /// and moving dt vel[i]: moved[i] = 1 when it would be reinserted. One call per range, so
    /// that the test inlines into the loop. Returns whether any would.
    bool leavingCircles(size_t begin, size_t end, const int* proxy, const Vec2* pos, const double* radius,
                      const Vec2* vel, double dt, uint8_t* moved) const;
    /// leavingCircles for a world with polygons (clear(true)), each particle by its own box
    /// (box[i]: a polygon's outline as it stands, a disc's circle), which changes its size as
    /// the outline turns.
    bool leavingBoxes(size_t begin, size_t end, const int* proxy, const BodyBox* box, const Vec2* vel, double dt,
                      uint8_t* moved) const;
    void remove(int proxy);
    /// The particles were renumbered: particle k is now the body of proxy[k] (it was that proxy's
    /// body before). The tree is unchanged; the stay boxes go with their bodies.
    void renumberParticles(const std::vector<int>& proxy);
    /// Empties the tree. outlines: the particles will be boxed by their own boxes and tested by
    /// leavingBoxes, not by their circles and leavingCircles.
    void clear(bool outlines = false);

    /// Do the fat AABBs of two proxies overlap?
    bool fatOverlap(int proxy_a, int proxy_b) const;

    /// Calls cb(BodyRef) for every other body whose fat AABB overlaps this proxy's fat AABB.
    template <class F>
    void forEachOverlap(int proxy, F&& cb) const
    {
        using Fn = std::remove_reference_t<F>;
        queryOverlaps(proxy, [](void* c, BodyRef other) { (*static_cast<Fn*>(c))(other); }, &cb);
    }

    double unitsPerMetre() const { return scale_; }

private:
    using OverlapFn = void (*)(void* context, BodyRef other);
    void queryOverlaps(int proxy, OverlapFn fn, void* context) const;

    /// Where a particle's centre may go, in metres, while the tree's fat box certainly keeps it
    /// (the tight box inside, the fat box not 4 margins too big), set at each insertion; with
    /// outlines, two per particle, where each corner of its box may go: x low, y low, x high,
    /// y high, rounded inwards to float (16 bytes, not 32). leavingCircles and leavingBoxes read
    /// these in particle order, and Box2D's own test (a 48-byte tree node) only for a centre or
    /// corner outside them. Kept per particle, not per proxy: proxy ids run to twice the bodies (the
    /// tree's inner nodes share the id space), so per proxy they cost 32 bytes a particle.
    struct StayBox {
        float bound[4];
    };
    void keepStayBox(int proxy, const Vec2& lo, const Vec2& hi);

    struct Tree; ///< b2DynamicTree (box2d_broadphase.cpp)
    double scale_;
    std::unique_ptr<Tree> tree_;
    std::vector<BodyRef> body_;  ///< per proxy id (Box2D's user data cannot be changed)
    std::vector<StayBox> stay_;  ///< per particle, two with outlines (kept in add and move; walls have none)
    bool outlines_ = false;  ///< particles boxed by their outlines (clear)
};

} // namespace oh
