#include "polygon_contact.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact_geometry.h"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>

namespace oh {
namespace {

/// A Box2D polygon from shape s, in body coordinates scaled by `scale`. The shape is already
/// convex and counter-clockwise, so the fields are filled directly rather than by Set(), which
/// would recompute a hull every step.
b2PolygonShape box2dPolygon(const PolygonShape& s, double scale)
{
    b2PolygonShape poly;
    poly.m_count = s.count;
    poly.m_radius = 0.0f;
    poly.m_centroid.SetZero();
    for (int k = 0; k < s.count; ++k)
        poly.m_vertices[k].Set(float(s.v[k].x() * scale), float(s.v[k].y() * scale));
    for (int k = 0; k < s.count; ++k) {
        b2Vec2 e = poly.m_vertices[(k + 1) % s.count] - poly.m_vertices[k];
        poly.m_normals[k] = b2Cross(e, 1.0f);
        poly.m_normals[k].Normalize();
    }
    return poly;
}

b2Transform transformOf(const Vec2& pos_rel, double angle, double scale)
{
    return b2Transform(b2Vec2(float(pos_rel.x() * scale), float(pos_rel.y() * scale)), b2Rot(float(angle)));
}

/// A body's outline in double, in the pair-local frame (m): polygon vertices, an edge's two
/// end points, or a circle (count 0, centre and radius).
struct Outline {
    int count = 0;
    Vec2 v[kMaxPolygonVertices];
    Vec2 centre = Vec2::Zero();
    double radius = 0;
};

Outline polygonOutline(const Particles& p, int i, const Vec2& origin)
{
    Outline o;
    const PolygonShape& s = p.shapes[p.shape[i]];
    const double c = std::cos(p.angle[i]), sn = std::sin(p.angle[i]);
    o.count = s.count;
    o.centre = p.pos[i] - origin;
    for (int k = 0; k < o.count; ++k) o.v[k] = o.centre + Vec2(c * s.v[k].x() - sn * s.v[k].y(), sn * s.v[k].x() + c * s.v[k].y());
    return o;
}

/// The face of `ref` whose outward normal is closest to n, as (first vertex, unit normal).
/// For an edge (2 vertices) both sides are faces.
std::pair<Vec2, Vec2> faceAlong(const Outline& ref, const Vec2& n)
{
    double best = -2;
    std::pair<Vec2, Vec2> face{ref.v[0], n};
    const int faces = ref.count == 2 ? 2 : ref.count;
    for (int k = 0; k < faces; ++k) {
        const Vec2 a = ref.count == 2 ? ref.v[0] : ref.v[k], b = ref.count == 2 ? ref.v[1] : ref.v[(k + 1) % ref.count];
        Vec2 fn = Vec2(b.y() - a.y(), a.x() - b.x()).normalized();  // outward for counter-clockwise
        if (ref.count == 2 && k == 1) fn = -fn;
        if (fn.dot(n) > best) best = fn.dot(n), face = {a, fn};
    }
    return face;
}

/// Box2D finds the contact's features in float; the numbers are redone here in double: the
/// reference face and, where the point is a vertex of the incident body, that vertex. A point
/// Box2D made by clipping keeps its float position (an error along the face, not across it).
ManifoldContact fromManifold(const b2Manifold& m, const b2Transform& xa, const Outline& oa, const b2Transform& xb,
                             const Outline& ob, const Vec2& origin, double scale)
{
    ManifoldContact out;
    if (m.pointCount == 0) return out;
    b2WorldManifold wm;
    wm.Initialize(&m, xa, oa.count == 0 ? float(oa.radius * scale) : 0.0f, xb, ob.count == 0 ? float(ob.radius * scale) : 0.0f);
    const Vec2 n_ab = Vec2(wm.normal.x, wm.normal.y).normalized();
    const bool ref_a = m.type != b2Manifold::e_faceB;
    const Outline& ref = ref_a ? oa : ob;
    const Outline& inc = ref_a ? ob : oa;
    out.count = m.pointCount;
    out.normal = n_ab;
    if (inc.count == 0) {
        // A circle against a polygon face or vertex region: Box2D's localPoint is the vertex
        // in a vertex region and the face centre otherwise; the closed form then in double.
        const Vec2 c = inc.centre;
        const b2Vec2 lpw = b2Mul(ref_a ? xa : xb, m.localPoint);
        const Vec2 lp = Vec2(lpw.x, lpw.y) / scale;
        double size = 0;
        for (int k = 0; k < ref.count; ++k) size = std::max(size, (ref.v[k] - ref.centre).norm());
        int vertex = -1;
        for (int k = 0; k < ref.count; ++k)
            if ((lp - ref.v[k]).norm() < 1e-5 * size) vertex = k;
        Vec2 n;
        double overlap;
        if (vertex >= 0) {
            n = (c - ref.v[vertex]).normalized();
            overlap = inc.radius - (c - ref.v[vertex]).norm();
        } else {
            const auto [v0, fn] = faceAlong(ref, ref_a ? n_ab : Vec2(-n_ab));
            n = fn;
            overlap = inc.radius - (c - v0).dot(fn);
        }
        out.normal = ref_a ? n : Vec2(-n);
        out.overlap[0] = overlap;
        out.point[0] = origin + c - n * (inc.radius - 0.5 * overlap);
        out.feature[0] = m.points[0].id.key;
        return out;
    }
    const auto [face_v, face_n] = faceAlong(ref, ref_a ? n_ab : Vec2(-n_ab));
    out.normal = ref_a ? face_n : Vec2(-face_n);
    for (int k = 0; k < m.pointCount; ++k) {
        const b2ContactFeature& cf = m.points[k].id.cf;
        const bool is_vertex = ref_a ? cf.typeB == b2ContactFeature::e_vertex : cf.typeA == b2ContactFeature::e_vertex;
        const int index = ref_a ? cf.indexB : cf.indexA;
        // The incident point Box2D used: the mid point moved back by half the separation.
        const Vec2 mid = Vec2(wm.points[k].x, wm.points[k].y) / scale;
        const double sep_f = double(wm.separations[k]) / scale;
        Vec2 q = ref_a ? Vec2(mid + 0.5 * sep_f * n_ab) : Vec2(mid - 0.5 * sep_f * n_ab);
        if (is_vertex && index < inc.count && (inc.v[index] - q).norm() < 1e-3 * inc.v[index].norm() + 1e-9) q = inc.v[index];
        const double sep = (q - face_v).dot(face_n);
        out.overlap[k] = -sep;
        out.point[k] = origin + q - 0.5 * sep * face_n;
        out.feature[k] = m.points[k].id.key;
    }
    return out;
}

} // namespace

struct Box2dPolygons::Table {
    std::vector<b2PolygonShape> shapes;
};

Box2dPolygons::Box2dPolygons(const Particles& p, double units_per_m) : table_(std::make_unique<Table>()), scale_(units_per_m)
{
    for (const PolygonShape& shape : p.shapes) table_->shapes.push_back(box2dPolygon(shape, units_per_m));
}

Box2dPolygons::~Box2dPolygons() = default;

ManifoldContact particleManifold(const Particles& p, int i, int j, const Box2dPolygons& polygons)
{
    const double s = polygons.unitsPerMetre();
    const auto& table = polygons.table().shapes;
    const Vec2 origin = p.pos[i];
    // Bounding circles apart: no contact, and no need to ask Box2D (most candidate pairs).
    const double reach = p.radius[i] + p.radius[j];
    if ((p.pos[j] - origin).squaredNorm() >= reach * reach) return ManifoldContact{};
    const b2Transform xa = transformOf(Vec2::Zero(), p.angle[i], s);
    const b2Transform xb = transformOf(p.pos[j] - origin, p.angle[j], s);
    b2Manifold m;
    if (!p.isDisc(i) && !p.isDisc(j)) {
        b2CollidePolygons(&m, &table[p.shape[i]], xa, &table[p.shape[j]], xb);
        return fromManifold(m, xa, polygonOutline(p, i, origin), xb, polygonOutline(p, j, origin), origin, s);
    }
    // One disc: Box2D wants the polygon first; the normal is turned round if the disc is i.
    const bool disc_first = p.isDisc(i);
    const int poly = disc_first ? j : i, disc = disc_first ? i : j;
    const b2Transform xp = disc_first ? xb : xa, xd = disc_first ? xa : xb;
    const b2PolygonShape& a = table[p.shape[poly]];
    b2CircleShape c;
    c.m_p.SetZero();
    c.m_radius = float(p.radius[disc] * s);
    b2CollidePolygonAndCircle(&m, &a, xp, &c, xd);
    Outline circle;
    circle.centre = p.pos[disc] - origin;
    circle.radius = p.radius[disc];
    ManifoldContact out = fromManifold(m, xp, polygonOutline(p, poly, origin), xd, circle, origin, s);
    if (disc_first) out.normal = -out.normal;
    return out;
}

ManifoldContact segmentPolygonManifold(const Vec2& a, const Vec2& b, const Particles& p, int j, const Box2dPolygons& polygons)
{
    const double s = polygons.unitsPerMetre();
    const Vec2 origin = p.pos[j];
    ContactPoint near;
    if (!segmentDiscContact(a, b, origin, p.radius[j], near)) return ManifoldContact{};  // bounding circle clear
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(float((a.x() - origin.x()) * s), float((a.y() - origin.y()) * s)),
                     b2Vec2(float((b.x() - origin.x()) * s), float((b.y() - origin.y()) * s)));
    edge.m_radius = 0.0f;
    const b2PolygonShape& poly = polygons.table().shapes[p.shape[j]];
    const b2Transform xe = b2Transform(b2Vec2(0, 0), b2Rot(0)), xp = transformOf(Vec2::Zero(), p.angle[j], s);
    b2Manifold m;
    b2CollideEdgeAndPolygon(&m, &edge, xe, &poly, xp);
    Outline e;
    e.count = 2;
    e.v[0] = a - origin, e.v[1] = b - origin;
    e.centre = 0.5 * (e.v[0] + e.v[1]);
    return fromManifold(m, xe, e, xp, polygonOutline(p, j, origin), origin, s);
}

} // namespace oh
