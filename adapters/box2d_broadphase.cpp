#include "box2d_broadphase.h"

#include <algorithm>
#include <cstring>
#include <box2d/b2_common.h>
#include <box2d/b2_dynamic_tree.h>

namespace oh {

// The package's version (CMake's box2d_VERSION): Box2D 2.4.1's own b2_version still says 2.4.0.
std::string box2dVersion() { return OREHOLD_BOX2D_VERSION; }

namespace {

b2AABB toBox2d(double scale, const Vec2& lo, const Vec2& hi)
{
    b2AABB box;
    box.lowerBound.Set(static_cast<float>(lo.x() * scale), static_cast<float>(lo.y() * scale));
    box.upperBound.Set(static_cast<float>(hi.x() * scale), static_cast<float>(hi.y() * scale));
    return box;
}

/// b2DynamicTree::MoveProxy's decision in 2.4.1, in its own float operations, so that the two
/// never disagree: the tight box must lie in the tree's fat box, and the fat box must not have
/// grown beyond the new one by more than 4 margins (a body that moved fast and stopped).
inline bool leavesFat(const b2AABB& tree, double scale, const Vec2& lo, const Vec2& hi, const Vec2& displacement)
{
    const b2AABB aabb = toBox2d(scale, lo, hi);
    const b2Vec2 r(b2_aabbExtension, b2_aabbExtension);
    b2AABB fat;
    fat.lowerBound = aabb.lowerBound - r;
    fat.upperBound = aabb.upperBound + r;
    const b2Vec2 d = b2_aabbMultiplier * b2Vec2(static_cast<float>(displacement.x() * scale),
                                                static_cast<float>(displacement.y() * scale));
    // Box2D adds d to the lower bound where d < 0, else to the upper; adding zero to the other is
    // exact, and leaves no branch to mispredict on the jitter of a settled packing.
    fat.lowerBound.x += std::min(d.x, 0.0f);
    fat.upperBound.x += std::max(d.x, 0.0f);
    fat.lowerBound.y += std::min(d.y, 0.0f);
    fat.upperBound.y += std::max(d.y, 0.0f);
    if (!tree.Contains(aabb)) return true;
    b2AABB huge;
    huge.lowerBound = fat.lowerBound - 4.0f * r;
    huge.upperBound = fat.upperBound + 4.0f * r;
    return !huge.Contains(tree);
}

using Lanes = float __attribute__((vector_size(16)));
using Doubles = double __attribute__((vector_size(32)));  // four lanes, converted to Lanes

/// leavesFat on a FatBox, lane by lane: the same float operations, the upper corner's negated
/// (IEEE rounding is symmetric in sign, so they give the same numbers negated; a zero may change
/// sign, which no comparison sees). No branch, and two or four lanes per operation.
inline bool leavesFatBox(const Lanes& tree, double scale, const Vec2& pos, double radius, const Vec2& displacement)
{
    const Lanes flip = {1, 1, -1, -1};
    // toBox2d's corners, pos -+ r, and the displacement, scaled in double and rounded to float.
    const Doubles corners = (Doubles{pos.x(), pos.y(), pos.x(), pos.y()} + Doubles{-radius, -radius, radius, radius}) * scale;
    const Lanes aabb = __builtin_convertvector(corners, Lanes) * flip;
    const Doubles moves = Doubles{displacement.x(), displacement.y(), displacement.x(), displacement.y()} * scale;
    const Lanes d = __builtin_convertvector(moves, Lanes) * (b2_aabbMultiplier * flip);
    // std::min(d, 0.0f) on the lower lanes, -std::max(d, 0.0f) on the upper ones (NaN kept).
    const Lanes zero = {0, 0, 0, 0};
    const Lanes fat = (aabb - b2_aabbExtension) + (d > zero ? zero : d);
    const Lanes huge = fat - 4.0f * b2_aabbExtension;
    const auto inside = (tree <= aabb) & (huge <= tree);  // tree.Contains(aabb) && huge.Contains(tree)
    return !(inside[0] & inside[1] & inside[2] & inside[3]);
}

} // namespace

struct Box2dBroadphase::Tree : b2DynamicTree {};

Box2dBroadphase::Box2dBroadphase(double skin_m) : scale_(b2_aabbExtension / skin_m), tree_(std::make_unique<Tree>()) {}
Box2dBroadphase::~Box2dBroadphase() = default;
Box2dBroadphase::Box2dBroadphase(Box2dBroadphase&&) noexcept = default;
Box2dBroadphase& Box2dBroadphase::operator=(Box2dBroadphase&&) noexcept = default;

void Box2dBroadphase::clear()
{
    tree_ = std::make_unique<Tree>();
    body_.clear();
    fat_.clear();
}

void Box2dBroadphase::keepFatBox(int proxy)
{
    const b2AABB& box = tree_->GetFatAABB(proxy);
    fat_[size_t(proxy)] = FatBox{{box.lowerBound.x, box.lowerBound.y, -box.upperBound.x, -box.upperBound.y}};
}

int Box2dBroadphase::add(BodyRef body, const Vec2& lo, const Vec2& hi)
{
    const int proxy = tree_->CreateProxy(toBox2d(scale_, lo, hi), nullptr);
    if (size_t(proxy) >= body_.size()) body_.resize(size_t(proxy) + 1), fat_.resize(size_t(proxy) + 1);
    body_[size_t(proxy)] = body;
    keepFatBox(proxy);
    return proxy;
}

bool Box2dBroadphase::move(int proxy, const Vec2& lo, const Vec2& hi, const Vec2& displacement)
{
    const b2Vec2 d(static_cast<float>(displacement.x() * scale_),
                   static_cast<float>(displacement.y() * scale_));
    const bool moved = tree_->MoveProxy(proxy, toBox2d(scale_, lo, hi), d);
    if (moved) keepFatBox(proxy);
    return moved;
}

bool Box2dBroadphase::leaves(int proxy, const Vec2& lo, const Vec2& hi, const Vec2& displacement) const
{
    return leavesFat(tree_->GetFatAABB(proxy), scale_, lo, hi, displacement);
}

bool Box2dBroadphase::leavingCircles(size_t begin, size_t end, const int* proxy, const Vec2* pos, const double* radius,
                                     const Vec2* vel, double dt, uint8_t* moved) const
{
    // Locals: the byte store into moved may alias anything, the members included.
    const FatBox* const fat = fat_.data();
    const double scale = scale_;
    bool any = false;
    for (size_t i = begin; i < end; ++i) {
        Lanes tree;
        std::memcpy(&tree, &fat[proxy[i]], sizeof tree);
        moved[i] = leavesFatBox(tree, scale, pos[i], radius[i], dt * vel[i]);
        any |= moved[i] != 0;
    }
    return any;
}

void Box2dBroadphase::queryOverlaps(int proxy, OverlapFn fn, void* context) const
{
    struct Query {
        const BodyRef* body;
        int self;
        OverlapFn fn;
        void* context;
        bool QueryCallback(int32 id)
        {
            if (id != self) fn(context, body[id]);
            return true;
        }
    } q{body_.data(), proxy, fn, context};
    tree_->Query(&q, tree_->GetFatAABB(proxy));
}

void Box2dBroadphase::remove(int proxy) { tree_->DestroyProxy(proxy); }

bool Box2dBroadphase::fatOverlap(int a, int b) const
{
    return b2TestOverlap(tree_->GetFatAABB(a), tree_->GetFatAABB(b));
}

} // namespace oh
