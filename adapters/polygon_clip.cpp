#include "polygon_clip.h"

#include <cstdint>
#include <limits>

#include "double2.h"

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

/// The largest over a's faces of the smallest distance of b's vertices in front of that face,
/// and the face (the first one on a tie); it stops at the first positive one, a separating axis.
/// b's nearest vertex along any direction lies at least b's inradius behind b's centroid: a face
/// whose centroid distance less that inradius is below the best so far cannot win, and is
/// skipped (a thousandth of the inradius is kept as margin, far above rounding, so the skip
/// never changes the answer). The face `start` goes first where it is one of a's (the pair's
/// best face of the last step: it most often still is), or else the face with the centroid
/// furthest in front. Which goes first does not change the answer, only how soon it is found.
double maxSeparation(const ConvexOutline& a, const ConvexOutline& b, int& face, int start)
{
    double bound[kMaxPolygonVertices];
    for (int i = 0; i < a.count; ++i) bound[i] = a.nx[i] * b.centre.x() + a.ny[i] * b.centre.y() - a.plane[i];
    int first = start;
    if (first < 0 || first >= a.count) {
        // The running best is kept in a register: read back from bound[], each step waited on the last.
        double top = bound[0];
        first = 0;
        for (int i = 1; i < a.count; ++i)
            if (bound[i] > top) top = bound[i], first = i;
    }
    // Two vertices at a time, each lane its own running minimum (a minimum is exact, so the
    // order does not change it); an odd last vertex fills both lanes. The offset comes off once.
    const auto separation = [&](int i) {
        const Double2 nx = broadcast2(a.nx[i]), ny = broadcast2(a.ny[i]);
        Double2 s = broadcast2(std::numeric_limits<double>::infinity());
        int j = 0;
        for (; j + 1 < b.count; j += 2) s = min2(nx * load2(b.x + j) + ny * load2(b.y + j), s);
        if (j < b.count) s = min2(nx * broadcast2(b.x[j]) + ny * broadcast2(b.y[j]), s);
        return std::min(s[0], s[1]) - a.plane[i];
    };
    double best = separation(first);
    face = first;
    if (best > 0.0) return best;
    // The faces that may still beat the first, as bits by face: the best only grows, so a face
    // skipped against the first's is skipped later too. Found without a branch per face; the
    // profile's costliest line was that skip, mispredicted. The order they are visited in decides
    // only which separating face is reported when several separate.
    const double behind = 0.999 * b.inradius;
    uint32_t left = 0;
    for (int i = 0; i < a.count; ++i) left |= uint32_t(bound[i] - behind >= best) << i;
    left &= ~(1u << first);
    while (left != 0) {
        const int i = __builtin_ctz(left);
        left &= left - 1;
        if (bound[i] - behind < best) continue;
        const double s = separation(i);
        if (s > best || (s == best && i < face)) best = s, face = i;
        if (best > 0.0) break;
    }
    return best;
}

/// Keeps the part of segment [p0, p1] (feature keys k0, k1) where n.x <= offset, Box2D's
/// b2ClipSegmentToLine: the kept end points first, then the cut point, which belongs to reference
/// vertex `ref_vertex` and the incident vertex of k0. False when fewer than two points are left.
/// In registers: the arrays of Box2D's version went through memory, among the profile's
/// costliest lines.
[[gnu::always_inline]] inline bool clipToLine(Vec2& p0, uint32_t& k0, Vec2& p1, uint32_t& k1, const Vec2& n, double offset,
                                              int ref_vertex)
{
    const double d0 = n.dot(p0) - offset, d1 = n.dot(p1) - offset;
    if (d0 <= 0.0 && d1 <= 0.0) return true;
    if (!(d0 * d1 < 0.0)) return false;
    const Vec2 cut = p0 + (d0 / (d0 - d1)) * (p1 - p0);
    const uint32_t cut_key = featureKey(ref_vertex, int(k0 >> 8 & 0xffu), kVertex, kFace);
    if (d0 > 0.0) p0 = p1, k0 = k1;  // the end kept
    p1 = cut, k1 = cut_key;
    return true;
}

/// Whether a's face k has every vertex of b in front of it.
bool separates(const ConvexOutline& a, const ConvexOutline& b, int k)
{
    if (k >= a.count) return false;
    for (int j = 0; j < b.count; ++j)
        if (a.nx[k] * b.x[j] + a.ny[k] * b.y[j] <= a.plane[k]) return false;  // this vertex is behind the face
    return true;
}

/// ref's face `face` as the reference, inc's edge `edge` clipped to the face's sides; the points
/// behind the face into out, and whether there are any. flip: ref is body b (the normal still
/// points from a to b).
bool clipIncident(const ConvexOutline& ref, const ConvexOutline& inc, int face, int edge, bool flip, ManifoldContact& out)
{
    out.count = 0;
    const int i2 = edge + 1 < inc.count ? edge + 1 : 0;
    Vec2 p[2] = {inc.v(edge), inc.v(i2)};
    uint32_t key[2] = {featureKey(face, edge, kFace, kVertex), featureKey(face, i2, kFace, kVertex)};
    const int iv1 = face, iv2 = face + 1 < ref.count ? face + 1 : 0;
    const Vec2 normal = ref.n(face);  // outward for counter-clockwise: (tangent.y, -tangent.x)
    const Vec2 tangent(-normal.y(), normal.x());
    if (!clipToLine(p[0], key[0], p[1], key[1], -tangent, -tangent.dot(ref.v(iv1)), iv1)) return false;
    if (!clipToLine(p[0], key[0], p[1], key[1], tangent, tangent.dot(ref.v(iv2)), iv2)) return false;
    out.normal = flip ? Vec2(-normal) : normal;
    for (int k = 0; k < 2; ++k) {
        const double sep = normal.dot(p[k]) - ref.plane[face];
        if (sep > 0.0) continue;
        out.overlap[out.count] = -sep;
        out.point[out.count] = p[k] - 0.5 * sep * normal;  // the middle of the overlap
        out.feature[out.count] = flip ? swapped(key[k]) : key[k];
        ++out.count;
    }
    return out.count > 0;
}

} // namespace

int incidentEdge(const ConvexOutline& ref, int face, const ConvexOutline& inc, int start)
{
    const int n = inc.count;
    const auto against = [&](int i) { return ref.nx[face] * inc.nx[i] + ref.ny[face] * inc.ny[i]; };
    const auto next = [n](int i) { return i + 1 < n ? i + 1 : 0; };
    const auto prev = [n](int i) { return i > 0 ? i - 1 : n - 1; };
    int i = start;
    double d = against(i), d_next = against(next(i)), d_prev = against(prev(i));
    // Strictly downhill only, so at most n - 1 steps (a NaN stops at once).
    if (d_next < d) {
        do i = next(i), d_prev = d, d = d_next, d_next = against(next(i));
        while (d_next < d);
    } else if (d_prev < d) {
        do i = prev(i), d_next = d, d = d_prev, d_prev = against(prev(i));
        while (d_prev < d);
    }
    // Two lowest side by side (a vertex pointing straight at the face): the lower index.
    if (d_next == d && next(i) < i) return next(i);
    if (d_prev == d && prev(i) < i) return prev(i);
    return i;
}

ManifoldContact collidePolygons(const ConvexOutline& a, const ConvexOutline& b, double tol_m, uint8_t* axis)
{
    // One result, returned by every path: built in place in the caller's (no copies).
    ManifoldContact out;
    out.count = 0;
    // The pair's hint (axis): a separating face of the last step, tried first; or, for a pair
    // that touched, its two best faces, where the searches start.
    constexpr int kTouching = 1 + 2 * kMaxPolygonVertices;
    int start_a = -1, start_b = -1;
    if (axis && *axis > 0 && *axis < kTouching) {
        const int k = *axis - 1;
        if (k < kMaxPolygonVertices ? separates(a, b, k) : separates(b, a, k - kMaxPolygonVertices)) return out;
    } else if (axis && *axis >= kTouching) {
        start_a = (*axis - kTouching) % kMaxPolygonVertices, start_b = (*axis - kTouching) / kMaxPolygonVertices;
    }
    int face_a = 0, face_b = 0;
    const double sep_a = maxSeparation(a, b, face_a, start_a);
    if (axis) *axis = sep_a > 0.0 ? uint8_t(1 + face_a) : 0;
    if (sep_a > 0.0) return out;
    const double sep_b = maxSeparation(b, a, face_b, start_b);
    if (axis)
        *axis = sep_b > 0.0 ? uint8_t(1 + kMaxPolygonVertices + face_b) : uint8_t(kTouching + face_a + kMaxPolygonVertices * face_b);
    if (sep_b > 0.0) return out;
    // Box2D's incident edge is the one whose normal is most against the reference face's. Of
    // two nearly collinear edges it can take the short one beside the face, which clips to
    // nothing while the bodies overlap (irregular hulls: they sank into each other unresisted).
    // Then its neighbours are tried, nearer to antiparallel first, then the other body's face
    // as the reference (the two are near a tie there).
    const bool flip = sep_b > sep_a + tol_m;
    for (const bool f : {flip, !flip}) {
        const ConvexOutline& ref = f ? b : a;
        const ConvexOutline& inc = f ? a : b;
        const int face = f ? face_b : face_a;
        const auto against = [&](int i) { return ref.nx[face] * inc.nx[i] + ref.ny[face] * inc.ny[i]; };
        // From inc's own best face: the incident edge itself face on face, or one beside it.
        const int i1 = incidentEdge(ref, face, inc, f ? face_a : face_b);
        const int prev = i1 > 0 ? i1 - 1 : inc.count - 1, next = i1 + 1 < inc.count ? i1 + 1 : 0;
        const bool prev_first = against(prev) <= against(next);
        for (const int edge : {i1, prev_first ? prev : next, prev_first ? next : prev})
            if (clipIncident(ref, inc, face, edge, f, out)) return out;
    }
    return out;
}

} // namespace oh
