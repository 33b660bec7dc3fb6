#include "polygon_contact.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact_geometry.h"
#include "double2.h"
#include "polygon_clip.h"
#include "sin_cos.h"

#include <box2d/b2_circle_shape.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_polygon_shape.h>

namespace oh {

/// A polygon's pose in one step, by coordinate (polygon_clip.h): its vertices where they stand
/// (m), its unit face normals, and each face's offset normal[k].v[k] (m), so that a pair's
/// separations need no per-pair moves. World coordinates in double: at 100 m from the origin a
/// difference rounds at 1e-14 m, far below any overlap the contact law resolves.
struct Box2dPolygons::Pose {
    int count = 0;
    double x[kMaxPolygonVertices], y[kMaxPolygonVertices];
    double nx[kMaxPolygonVertices], ny[kMaxPolygonVertices];
    double plane[kMaxPolygonVertices];
    Vec2 v(int k) const { return Vec2(x[k], y[k]); }
    Vec2 normal(int k) const { return Vec2(nx[k], ny[k]); }
    /// As collidePolygons reads it: no copies of the arrays.
    ConvexOutline outline(const Vec2& centroid, double inradius) const { return {count, x, y, nx, ny, plane, centroid, inradius}; }
};

namespace {
using Pose = Box2dPolygons::Pose;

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

/// A body's outline in double, in the pair-local frame (m): polygon vertices, an edge's two
/// end points, or a circle (count 0, centre and radius). For a polygon, its pose and its
/// turned face normals.
struct Outline {
    int count = 0;
    Vec2 v[kMaxPolygonVertices];
    Vec2 centre = Vec2::Zero();
    double radius = 0;
    const Pose* pose = nullptr;
    double inradius = 0;  ///< polygons: centroid to nearest face, m
};

/// The face of `ref` whose outward normal is closest to n, as (first vertex, unit normal).
/// For an edge (2 vertices) both sides are faces. A polygon's face is picked by its turned
/// normal; only that face's normal is then computed from the vertices.
std::pair<Vec2, Vec2> faceAlong(const Outline& ref, const Vec2& n)
{
    if (ref.count == 2) {
        const Vec2 fn = Vec2(ref.v[1].y() - ref.v[0].y(), ref.v[0].x() - ref.v[1].x()).normalized();
        return fn.dot(n) >= -fn.dot(n) ? std::pair<Vec2, Vec2>{ref.v[0], fn} : std::pair<Vec2, Vec2>{ref.v[0], -fn};
    }
    int best = 0;
    for (int k = 1; k < ref.count; ++k)
        if (ref.pose->normal(k).dot(n) > ref.pose->normal(best).dot(n)) best = k;
    const Vec2 a = ref.v[best], b = ref.v[(best + 1) % ref.count];
    return {a, Vec2(b.y() - a.y(), a.x() - b.x()).normalized()};  // outward for counter-clockwise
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
    /// Per shape, in the body frame, by coordinate: vertices (m) and unit face normals, zero
    /// past the count (an odd count's pair is read whole: its second is the centroid).
    struct BodyOutline {
        double x[kMaxPolygonVertices], y[kMaxPolygonVertices];
        double nx[kMaxPolygonVertices], ny[kMaxPolygonVertices];
    };
    std::vector<BodyOutline> body;
    std::vector<double> inradius;  ///< per shape: centroid to nearest face, m
    std::vector<Pose> poses;  ///< per particle (empty without polygons); a disc's entry unused
};

Box2dPolygons::Box2dPolygons(const Particles& p, double units_per_m) : table_(std::make_unique<Table>()), scale_(units_per_m)
{
    for (const PolygonShape& shape : p.shapes) {
        table_->shapes.push_back(box2dPolygon(shape, units_per_m));
        Table::BodyOutline b{};
        double in = INFINITY;
        for (int k = 0; k < shape.count; ++k) {
            const Vec2 e = shape.v[(k + 1) % shape.count] - shape.v[k], n = Vec2(e.y(), -e.x()).normalized();
            b.x[k] = shape.v[k].x(), b.y[k] = shape.v[k].y(), b.nx[k] = n.x(), b.ny[k] = n.y();
            in = std::min(in, n.dot(shape.v[k]));
        }
        table_->body.push_back(b);
        table_->inradius.push_back(in);
    }
    if (p.shapes.empty()) return;  // discs only: no poses and no boxes (32 bytes a particle)
    table_->poses.resize(p.size());
    boxes_.resize(p.size());
    turn(p, 0, p.size());
}

Box2dPolygons::~Box2dPolygons() = default;

void Box2dPolygons::turn(const Particles& p, size_t begin, size_t end)
{
    // The sines and cosines of a batch first, in a loop of their own, two angles at a time: side
    // by side they cost a quarter of one at a time (sin_cos.h), and a pair in one register about
    // half again. A disc's too: no branch in that loop.
    constexpr size_t kBatch = 64;
    double sines[kBatch], cosines[kBatch];
    for (size_t b = begin; b < end; b += kBatch) {
        const size_t e = std::min(end, b + kBatch);
        size_t i = b;
        for (; i + 1 < e; i += 2) {
            Double2 s, c;
            sinCos2(load2(&p.angle[i]), s, c);
            store2(sines + (i - b), s), store2(cosines + (i - b), c);
        }
        if (i < e) sinCos(p.angle[i], sines[i - b], cosines[i - b]);
        for (size_t i = b; i < e; ++i) {
            if (!p.isDisc(i)) {
                turnOne(p, i, sines[i - b], cosines[i - b]);
                continue;
            }
            const double r = p.radius[i];
            boxes_[i] = BodyBox{p.pos[i].x() - r, p.pos[i].y() - r, p.pos[i].x() + r, p.pos[i].y() + r};
        }
    }
}

void Box2dPolygons::turnOne(const Particles& p, size_t i, double sn, double c)
{
    Pose& q = table_->poses[i];
    const Table::BodyOutline& s = table_->body[size_t(p.shape[i])];
    const int count = p.shapes[size_t(p.shape[i])].count;
    const Double2 cos2 = broadcast2(c), sin2 = broadcast2(sn);
    const Double2 at_x = broadcast2(p.pos[i].x()), at_y = broadcast2(p.pos[i].y());
    Double2 lo_x = at_x, lo_y = at_y, hi_x = at_x, hi_y = at_y;
    q.count = count;
    // Two vertices at a time. An odd count's last pair reads the zero past it: the centroid,
    // inside the box, and never read from the pose.
    for (int k = 0; k < count; k += 2) {
        const Double2 x = load2(s.x + k), y = load2(s.y + k), nx = load2(s.nx + k), ny = load2(s.ny + k);
        const Double2 vx = at_x + (cos2 * x - sin2 * y), vy = at_y + (sin2 * x + cos2 * y);
        const Double2 tx = cos2 * nx - sin2 * ny, ty = sin2 * nx + cos2 * ny;
        store2(q.x + k, vx), store2(q.y + k, vy);
        store2(q.nx + k, tx), store2(q.ny + k, ty);
        store2(q.plane + k, tx * vx + ty * vy);
        lo_x = min2(lo_x, vx), lo_y = min2(lo_y, vy), hi_x = max2(hi_x, vx), hi_y = max2(hi_y, vy);
    }
    boxes_[i] = BodyBox{std::min(lo_x[0], lo_x[1]), std::min(lo_y[0], lo_y[1]), std::max(hi_x[0], hi_x[1]), std::max(hi_y[0], hi_y[1])};
}

namespace {

/// Body i's outline in the pair-local frame about `origin`: a polygon from its pose, a disc as a circle.
Outline outlineOf(const Particles& p, int i, const Vec2& origin, const Box2dPolygons::Table& t)
{
    Outline o;
    o.centre = p.pos[i] - origin;
    if (p.isDisc(size_t(i))) {
        o.radius = p.radius[i];
        return o;
    }
    o.pose = &t.poses[size_t(i)];
    o.inradius = t.inradius[size_t(p.shape[i])];
    o.count = o.pose->count;
    for (int k = 0; k < o.count; ++k) o.v[k] = o.pose->v(k) - origin;
    return o;
}

/// Body i's Box2D transform with its centre at pos_rel (m) from the pair's origin. Only pairs
/// with a disc or a wall go through Box2D; their turn is computed here rather than per step.
b2Transform transformOf(const Particles& p, int i, const Vec2& pos_rel, double scale)
{
    return b2Transform(b2Vec2(float(pos_rel.x() * scale), float(pos_rel.y() * scale)), b2Rot(float(p.angle[i])));
}

} // namespace

ManifoldContact particleManifold(const Particles& p, int i, int j, const Box2dPolygons& polygons, uint8_t* axis)
{
    const double s = polygons.unitsPerMetre();
    const Box2dPolygons::Table& t = polygons.table();
    const Vec2 origin = p.pos[i];
    // Bounding circles apart: no contact, and no need to ask Box2D (most candidate pairs).
    const double reach = p.radius[i] + p.radius[j];
    if ((p.pos[j] - origin).squaredNorm() >= reach * reach) return ManifoldContact{};
    if (!p.isDisc(i) && !p.isDisc(j)) {
        // Both poses as they stand: no copies of the outlines (the profile's third largest cost).
        const Pose& pa = t.poses[size_t(i)];
        const Pose& pb = t.poses[size_t(j)];
        // Box2D's tolerance for the reference face, in metres.
        return collidePolygons(pa.outline(p.pos[i], t.inradius[size_t(p.shape[i])]), pb.outline(p.pos[j], t.inradius[size_t(p.shape[j])]),
                               0.1 * b2_linearSlop / s, axis);
    }
    const b2Transform xa = transformOf(p, i, Vec2::Zero(), s);
    const b2Transform xb = transformOf(p, j, p.pos[j] - origin, s);
    b2Manifold m;
    // One disc: Box2D wants the polygon first; the normal is turned round if the disc is i.
    const bool disc_first = p.isDisc(i);
    const int poly = disc_first ? j : i, disc = disc_first ? i : j;
    const b2Transform xp = disc_first ? xb : xa, xd = disc_first ? xa : xb;
    b2CircleShape c;
    c.m_p.SetZero();
    c.m_radius = float(p.radius[disc] * s);
    b2CollidePolygonAndCircle(&m, &t.shapes[size_t(p.shape[poly])], xp, &c, xd);
    ManifoldContact out = fromManifold(m, xp, outlineOf(p, poly, origin, t), xd, outlineOf(p, disc, origin, t), origin, s);
    if (disc_first) out.normal = -out.normal;
    return out;
}

ManifoldContact segmentPolygonManifold(const Vec2& a, const Vec2& b, const Particles& p, int j, const Box2dPolygons& polygons)
{
    const double s = polygons.unitsPerMetre();
    const Box2dPolygons::Table& t = polygons.table();
    const Vec2 origin = p.pos[j];
    ContactPoint near;
    if (!segmentDiscContact(a, b, origin, p.radius[j], near)) return ManifoldContact{};  // bounding circle clear
    b2EdgeShape edge;
    edge.SetTwoSided(b2Vec2(float((a.x() - origin.x()) * s), float((a.y() - origin.y()) * s)),
                     b2Vec2(float((b.x() - origin.x()) * s), float((b.y() - origin.y()) * s)));
    edge.m_radius = 0.0f;
    const b2Transform xe = b2Transform(b2Vec2(0, 0), b2Rot(0)), xp = transformOf(p, j, Vec2::Zero(), s);
    b2Manifold m;
    b2CollideEdgeAndPolygon(&m, &edge, xe, &t.shapes[size_t(p.shape[j])], xp);
    Outline e;
    e.count = 2;
    e.v[0] = a - origin, e.v[1] = b - origin;
    e.centre = 0.5 * (e.v[0] + e.v[1]);
    return fromManifold(m, xe, e, xp, outlineOf(p, j, origin, t), origin, s);
}

} // namespace oh
