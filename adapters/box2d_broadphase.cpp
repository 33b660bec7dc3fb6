#include "box2d_broadphase.h"

#include <algorithm>
#include <cmath>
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

} // namespace

struct Box2dBroadphase::Tree : b2DynamicTree {};

Box2dBroadphase::Box2dBroadphase(double skin_m) : scale_(b2_aabbExtension / skin_m), tree_(std::make_unique<Tree>()) {}
Box2dBroadphase::~Box2dBroadphase() = default;
Box2dBroadphase::Box2dBroadphase(Box2dBroadphase&&) noexcept = default;
Box2dBroadphase& Box2dBroadphase::operator=(Box2dBroadphase&&) noexcept = default;

void Box2dBroadphase::clear(bool outlines)
{
    outlines_ = outlines;
    tree_ = std::make_unique<Tree>();
    body_.clear();
    stay_.clear();
}

void Box2dBroadphase::keepStayBox(int proxy, const Vec2& lo, const Vec2& hi)
{
    // In tree units, per axis: the tight box may move by delta while the tree's box T still holds
    // it (delta >= -inner_lo, delta <= inner_hi) and is not 4 margins too big for it (delta <=
    // 5R - inner_lo, delta >= inner_hi - 5R; the displacement only stretches the huge box, so it
    // is left out). eps: 8 float spacings against the roundings of Box2D's float sums (the
    // edge sweeps of tests/test_broadphase.cpp found none that needed it; 1e-6 of the coordinates).
    const b2AABB& t = tree_->GetFatAABB(proxy);
    const b2AABB a = toBox2d(scale_, lo, hi);
    const double r5 = double(b2_aabbExtension) + double(4.0f * b2_aabbExtension);
    const double size = std::max({std::abs(t.lowerBound.x), std::abs(t.lowerBound.y), std::abs(t.upperBound.x),
                                  std::abs(t.upperBound.y)});
    const double eps = std::ldexp(size + r5, -20);
    // Kept in float, rounded inwards. An empty range (low > high) sends the body to Box2D's test
    // at every step.
    const auto keep = [](StayBox& box, int axis, double low, double high) {
        float& f_low = box.bound[axis];
        float& f_high = box.bound[2 + axis];
        f_low = static_cast<float>(low), f_high = static_cast<float>(high);
        if (double(f_low) < low) f_low = std::nextafter(f_low, INFINITY);
        if (double(f_high) > high) f_high = std::nextafter(f_high, -INFINITY);
    };
    const size_t body = size_t(body_[size_t(proxy)]);
    for (int axis = 0; axis < 2; ++axis) {
        const double t_lo = double(t.lowerBound(axis)), t_hi = double(t.upperBound(axis));
        if (outlines_) {
            // An outline's box changes its size as it turns: its corners are kept apart, the low
            // one from T's low corner to 5R above it, the high one from 5R below T's to T's.
            keep(stay_[2 * body], axis, (t_lo + eps) / scale_, (t_lo + r5 - eps) / scale_);
            keep(stay_[2 * body + 1], axis, (t_hi - r5 + eps) / scale_, (t_hi - eps) / scale_);
            continue;
        }
        const double centre = 0.5 * (lo(axis) + hi(axis));
        const double inner_lo = double(a.lowerBound(axis)) - t_lo;
        const double inner_hi = t_hi - double(a.upperBound(axis));
        keep(stay_[body], axis, centre + (std::max(-inner_lo, inner_hi - r5) + eps) / scale_,
             centre + (std::min(r5 - inner_lo, inner_hi) - eps) / scale_);
    }
}

int Box2dBroadphase::add(BodyRef body, const Vec2& lo, const Vec2& hi)
{
    const int proxy = tree_->CreateProxy(toBox2d(scale_, lo, hi), nullptr);
    if (size_t(proxy) >= body_.size()) body_.resize(size_t(proxy) + 1);
    body_[size_t(proxy)] = body;
    if (isWall(body)) return proxy;
    const size_t stride = outlines_ ? 2 : 1;
    if (stride * size_t(body) >= stay_.size()) stay_.resize(stride * (size_t(body) + 1));
    keepStayBox(proxy, lo, hi);
    return proxy;
}

bool Box2dBroadphase::move(int proxy, const Vec2& lo, const Vec2& hi, const Vec2& displacement)
{
    const b2Vec2 d(static_cast<float>(displacement.x() * scale_),
                   static_cast<float>(displacement.y() * scale_));
    const bool moved = tree_->MoveProxy(proxy, toBox2d(scale_, lo, hi), d);
    if (moved && !isWall(body_[size_t(proxy)])) keepStayBox(proxy, lo, hi);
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
    const StayBox* const stay = stay_.data();
    const double scale = scale_;
    bool any = false;
    for (size_t i = begin; i < end; ++i) {
        // A centre in its stay box cannot have left (keepStayBox); NaN is not in it.
        const float* b = stay[i].bound;
        const Vec2& c = pos[i];
        if (c.x() >= double(b[0]) && c.y() >= double(b[1]) && c.x() <= double(b[2]) && c.y() <= double(b[3])) {
            moved[i] = 0;
            continue;
        }
        const Vec2 r(radius[i], radius[i]);
        moved[i] = leavesFat(tree_->GetFatAABB(proxy[i]), scale, c - r, c + r, dt * vel[i]);
        any |= moved[i] != 0;
    }
    return any;
}

bool Box2dBroadphase::leavingBoxes(size_t begin, size_t end, const int* proxy, const BodyBox* box, const Vec2* vel,
                                   double dt, uint8_t* moved) const
{
    const StayBox* const stay = stay_.data();
    const double scale = scale_;
    const auto in = [](const float* b, double x, double y) {
        return x >= double(b[0]) && y >= double(b[1]) && x <= double(b[2]) && y <= double(b[3]);
    };
    bool any = false;
    for (size_t i = begin; i < end; ++i) {
        // Both corners in their stay boxes: the box cannot have left (keepStayBox).
        const BodyBox& b = box[i];
        if (in(stay[2 * i].bound, b.lo_x, b.lo_y) && in(stay[2 * i + 1].bound, b.hi_x, b.hi_y)) {
            moved[i] = 0;
            continue;
        }
        const bool left = leavesFat(tree_->GetFatAABB(proxy[i]), scale, b.lo(), b.hi(), dt * vel[i]);
        moved[i] = left;
        any |= left;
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

void Box2dBroadphase::renumberParticles(const std::vector<int>& proxy)
{
    const std::vector<StayBox> old = stay_;
    const size_t stride = outlines_ ? 2 : 1;
    for (size_t k = 0; k < proxy.size(); ++k) {
        const size_t from = size_t(body_[size_t(proxy[k])]);
        std::copy_n(old.begin() + ptrdiff_t(stride * from), stride, stay_.begin() + ptrdiff_t(stride * k));
        body_[size_t(proxy[k])] = BodyRef(k);
    }
}

bool Box2dBroadphase::fatOverlap(int a, int b) const
{
    return b2TestOverlap(tree_->GetFatAABB(a), tree_->GetFatAABB(b));
}

} // namespace oh
