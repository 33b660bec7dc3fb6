#include "polygon_shape.h"

#include <algorithm>
#include <cmath>

namespace oh {

PolygonMass polygonMass(const std::vector<Vec2>& v)
{
    // Triangles fanned from the first vertex (the shoelace formulas).
    PolygonMass m;
    const Vec2 o = v[0];
    double a = 0, jx = 0;
    Vec2 c = Vec2::Zero();
    for (size_t k = 1; k + 1 < v.size(); ++k) {
        const Vec2 e1 = v[k] - o, e2 = v[k + 1] - o;
        const double d = cross(e1, e2);
        a += 0.5 * d;
        c += d / 6.0 * (e1 + e2);
        jx += d / 12.0 * (e1.squaredNorm() + e1.dot(e2) + e2.squaredNorm());
    }
    m.area = a;
    const Vec2 c_rel = c / a;
    m.centroid = o + c_rel;
    m.polar = jx - a * c_rel.squaredNorm();  // parallel axes: from o to the centroid
    return m;
}

PolygonShape makeShape(std::vector<Vec2> v)
{
    double signed_area = 0;
    for (size_t k = 0; k < v.size(); ++k) signed_area += cross(v[k], v[(k + 1) % v.size()]);
    if (signed_area < 0) std::reverse(v.begin(), v.end());
    const Vec2 c = polygonMass(v).centroid;
    PolygonShape s;
    s.count = int(v.size());
    for (int k = 0; k < s.count; ++k) {
        s.v[k] = v[k] - c;
        s.bounding_radius = std::max(s.bounding_radius, s.v[k].norm());
    }
    return s;
}

PolygonShape regularPolygon(int n, double r_equiv, double angle_rad)
{
    // Area (n/2) R^2 sin(2 pi/n) = pi r^2.
    const double circum = r_equiv * std::sqrt(2.0 * M_PI / (n * std::sin(2.0 * M_PI / n)));
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
        const double t = angle_rad + 2.0 * M_PI * k / n;
        v.emplace_back(circum * std::cos(t), circum * std::sin(t));
    }
    return makeShape(v);
}

namespace {

/// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<Vec2> convexHull(std::vector<Vec2> p)
{
    std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    std::vector<Vec2> h(2 * p.size());
    size_t k = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
        h[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

} // namespace

PolygonShape irregularPolygon(Rng& rng, int n, double r_equiv, double elongation, double angularity)
{
    std::vector<Vec2> hull;
    // Redraw the rare hulls that lose so many points that fewer than 3 remain.
    while (hull.size() < 3) {
        std::vector<double> angles;
        for (int k = 0; k < n; ++k) angles.push_back(2.0 * M_PI * rng.uniform());
        std::sort(angles.begin(), angles.end());
        std::vector<Vec2> p;
        for (double t : angles) {
            const double rad = 1.0 + angularity * (2.0 * rng.uniform() - 1.0);
            p.emplace_back(rad * elongation * std::cos(t), rad * std::sin(t));
        }
        hull = convexHull(p);
    }
    const double turn = 2.0 * M_PI * rng.uniform(), c = std::cos(turn), s = std::sin(turn);
    const double scale = std::sqrt(M_PI * r_equiv * r_equiv / polygonMass(hull).area);
    for (Vec2& x : hull) x = scale * Vec2(c * x.x() - s * x.y(), s * x.x() + c * x.y());
    return makeShape(hull);
}

} // namespace oh
