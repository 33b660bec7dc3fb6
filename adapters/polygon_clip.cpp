#include "polygon_clip.h"

#include <cstdint>
#include <limits>

namespace oh {
namespace {

/// Box2D's b2ContactFeature as its key: indexA | indexB << 8 | typeA << 16 | typeB << 24.
constexpr uint32_t kVertex = 0, kFace = 1;
uint32_t featureKey(int index_a, int index_b, uint32_t type_a, uint32_t type_b)
{
    return uint32_t(index_a) | uint32_t(index_b) << 8 | type_a << 16 | type_b << 24;
}

/// The feature key with the bodies' roles exchanged (b's face was the reference).
uint32_t swapped(uint32_t key)
{
    return (key >> 8 & 0xffu) | (key & 0xffu) << 8 | (key >> 24 & 0xffu) << 16 | (key >> 16 & 0xffu) << 24;
}

struct ClipVertex {
    Vec2 v;
    uint32_t key = 0;
};

/// The largest over a's faces of the smallest distance of b's vertices in front of that face,
/// and the face (the first one on a tie); it stops at the first positive one, a separating axis.
/// b's nearest vertex along any direction lies at least b's inradius behind b's centroid: a face
/// whose centroid distance less that inradius is below the best so far cannot win, and is
/// skipped (a thousandth of the inradius is kept as margin, far above rounding, so the skip
/// never changes the answer). The face with the centroid furthest in front goes first.
double maxSeparation(const ConvexOutline& a, const ConvexOutline& b, int& face)
{
    // The running best is kept in a register: read back from bound[], each step waited on the last.
    double bound[kMaxPolygonVertices];
    int first = 0;
    double top = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < a.count; ++i) {
        bound[i] = a.n[i].dot(b.centre - a.v[i]);
        if (bound[i] > top) top = bound[i], first = i;
    }
    // Two running minima, even and odd vertices: half the chain of dependent min operations
    // (a minimum is exact, so the order does not change it).
    const auto separation = [&](int i) {
        double s0 = std::numeric_limits<double>::infinity(), s1 = s0;
        int j = 0;
        for (; j + 1 < b.count; j += 2) {
            s0 = std::min(s0, a.n[i].dot(b.v[j] - a.v[i]));
            s1 = std::min(s1, a.n[i].dot(b.v[j + 1] - a.v[i]));
        }
        if (j < b.count) s0 = std::min(s0, a.n[i].dot(b.v[j] - a.v[i]));
        return std::min(s0, s1);
    };
    double best = separation(first);
    face = first;
    if (best > 0.0) return best;
    // The faces that may still beat the first, as bits in the order they are visited (first + 1
    // on): the best only grows, so a face skipped against the first's is skipped later too. Found
    // without a branch per face; the profile's costliest line was that skip, mispredicted.
    const double behind = 0.999 * b.inradius;
    uint32_t left = 0;
    for (int k = 1; k < a.count; ++k) {
        const int i = first + k < a.count ? first + k : first + k - a.count;
        left |= uint32_t(bound[i] - behind >= best) << k;
    }
    while (left != 0) {
        const int k = __builtin_ctz(left);
        left &= left - 1;
        const int i = first + k < a.count ? first + k : first + k - a.count;
        if (bound[i] - behind < best) continue;
        const double s = separation(i);
        if (s > best || (s == best && i < face)) best = s, face = i;
        if (best > 0.0) break;
    }
    return best;
}

/// Keeps the part of segment in[0..1] behind the line n.x = offset (Box2D's b2ClipSegmentToLine);
/// a cut point belongs to reference vertex `ref_vertex` and the incident edge.
int clipToLine(ClipVertex out[2], const ClipVertex in[2], const Vec2& n, double offset, int ref_vertex)
{
    int count = 0;
    const double d0 = n.dot(in[0].v) - offset, d1 = n.dot(in[1].v) - offset;
    if (d0 <= 0.0) out[count++] = in[0];
    if (d1 <= 0.0) out[count++] = in[1];
    if (d0 * d1 < 0.0) {
        out[count].v = in[0].v + (d0 / (d0 - d1)) * (in[1].v - in[0].v);
        out[count].key = featureKey(ref_vertex, int(in[0].key >> 8 & 0xffu), kVertex, kFace);
        ++count;
    }
    return count;
}

/// Whether a's face k has every vertex of b in front of it.
bool separates(const ConvexOutline& a, const ConvexOutline& b, int k)
{
    if (k >= a.count) return false;
    for (int j = 0; j < b.count; ++j)
        if (a.n[k].dot(b.v[j] - a.v[k]) <= 0.0) return false;  // this vertex is behind the face
    return true;
}

/// ref's face `face` as the reference, inc's edge `edge` clipped to the face's sides; the points
/// behind the face. flip: ref is body b (the normal still points from a to b).
ManifoldContact clipIncident(const ConvexOutline& ref, const ConvexOutline& inc, int face, int edge, bool flip)
{
    ManifoldContact out;
    const int i2 = edge + 1 < inc.count ? edge + 1 : 0;
    const ClipVertex incident[2] = {{inc.v[edge], featureKey(face, edge, kFace, kVertex)},
                                    {inc.v[i2], featureKey(face, i2, kFace, kVertex)}};
    const int iv1 = face, iv2 = face + 1 < ref.count ? face + 1 : 0;
    const Vec2 v11 = ref.v[iv1], v12 = ref.v[iv2];
    const Vec2 tangent = (v12 - v11).normalized();
    const Vec2 normal(tangent.y(), -tangent.x());
    ClipVertex clip1[2], clip2[2];
    if (clipToLine(clip1, incident, -tangent, -tangent.dot(v11), iv1) < 2) return out;
    if (clipToLine(clip2, clip1, tangent, tangent.dot(v12), iv2) < 2) return out;
    out.normal = flip ? Vec2(-normal) : normal;
    for (const ClipVertex& c : clip2) {
        const double sep = normal.dot(c.v - v11);
        if (sep > 0.0) continue;
        out.overlap[out.count] = -sep;
        out.point[out.count] = c.v - 0.5 * sep * normal;  // the middle of the overlap
        out.feature[out.count] = flip ? swapped(c.key) : c.key;
        ++out.count;
    }
    return out;
}

} // namespace

ManifoldContact collidePolygons(const ConvexOutline& a, const ConvexOutline& b, double tol_m, uint8_t* axis)
{
    if (axis && *axis > 0) {
        const int k = *axis - 1;
        if (k < kMaxPolygonVertices ? separates(a, b, k) : separates(b, a, k - kMaxPolygonVertices)) return {};
    }
    int face_a = 0, face_b = 0;
    const double sep_a = maxSeparation(a, b, face_a);
    if (axis) *axis = sep_a > 0.0 ? uint8_t(1 + face_a) : 0;
    if (sep_a > 0.0) return {};
    const double sep_b = maxSeparation(b, a, face_b);
    if (axis && sep_b > 0.0) *axis = uint8_t(1 + kMaxPolygonVertices + face_b);
    if (sep_b > 0.0) return {};
    // Box2D's incident edge is the one whose normal is most against the reference face's. Of
    // two nearly collinear edges it can take the short one beside the face, which clips to
    // nothing while the bodies overlap (irregular hulls: they sank into each other unresisted).
    // Then its neighbours are tried, nearer to antiparallel first, then the other body's face
    // as the reference (the two are near a tie there).
    const bool flip = sep_b > sep_a + tol_m;
    ManifoldContact out;
    for (const bool f : {flip, !flip}) {
        const ConvexOutline& ref = f ? b : a;
        const ConvexOutline& inc = f ? a : b;
        const int face = f ? face_b : face_a;
        const auto against = [&](int i) { return ref.n[face].dot(inc.n[i]); };
        int i1 = 0;
        double most = against(0);
        for (int i = 1; i < inc.count; ++i) {
            const double d = against(i);
            if (d < most) most = d, i1 = i;
        }
        const int prev = i1 > 0 ? i1 - 1 : inc.count - 1, next = i1 + 1 < inc.count ? i1 + 1 : 0;
        const bool prev_first = against(prev) <= against(next);
        for (const int edge : {i1, prev_first ? prev : next, prev_first ? next : prev}) {
            out = clipIncident(ref, inc, face, edge, f);
            if (out.count > 0) return out;
        }
    }
    return out;
}

} // namespace oh
