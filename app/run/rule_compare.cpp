#include "run/rule_compare.h"

#include <algorithm>
#include <cmath>

#include "rules/dry_bulk.h"
#include "scenario/hold_section.h"

namespace oh {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Positions in the frame of gravity: (across, up).
struct GravityFrame {
    Vec2 up, across;
    Vec2 of(const Vec2& p) const { return Vec2(across.dot(p), up.dot(p)); }
};

/// The mean over columns one `column` wide between u0 and u1 (across) of the highest particle
/// top in each; NaN where no particle lies there.
double surfaceOver(const std::vector<Vec2>& at, const std::vector<double>& radius, double u0, double u1, double column)
{
    const int n = std::max(1, int(std::ceil((u1 - u0) / column)));
    std::vector<double> top(n, -INFINITY);
    for (size_t i = 0; i < at.size(); ++i) {
        const double u = at[i].x() - u0;
        if (u < 0 || u > n * column) continue;
        const int k = std::min(n - 1, int(u / column));
        top[k] = std::max(top[k], at[i].y() + radius[i]);
    }
    double sum = 0;
    int used = 0;
    for (double h : top)
        if (std::isfinite(h)) sum += h, ++used;
    return used ? sum / used : NAN;
}

/// The section the cargo fills, as a closed outline in the World's current frame: a hold's
/// outline carried along with its first plate (tilts move all plates alike), a box's sides and floor.
std::vector<Vec2> currentOutline(const ScenarioDef& sc, const World& w)
{
    const std::vector<WallState>& ws = w.wallStates();
    if (sc.container.type == ContainerType::box) return {ws[1].b, ws[1].a, ws[2].a, ws[2].b};  // left top, corners, right top
    const WallDef& ref = w.walls()[0];
    const Vec2 d0 = ref.p1 - ref.p0, d1 = ws[0].b - ws[0].a;
    const double turn = std::atan2(cross(d0, d1), d0.dot(d1)), c = std::cos(turn), sn = std::sin(turn);
    std::vector<Vec2> out;
    for (const Vec2& q : sc.container.outline) {
        const Vec2 r = q - ref.p0;
        out.push_back(ws[0].a + Vec2(c * r.x() - sn * r.y(), sn * r.x() + c * r.y()));
    }
    return out;
}

/// The integral of pa(point) over the part of the plate a -> b (frame of gravity) below z_C: by
/// Simpson's rule over that part, exact for the rule's pressures (quadratic along a plate).
template <class Pressure>
double forceBelowSurface(const Vec2& a, const Vec2& b, double z_c, Pressure pa)
{
    const double length = (b - a).norm();
    if (!(length > 0) || !std::isfinite(z_c)) return 0.0;
    double s0 = 0, s1 = 1;
    const double dz = b.y() - a.y();
    if (dz != 0) {
        const double cross = (z_c - a.y()) / dz;  // where the plate meets the surface
        if (dz > 0) s1 = std::min(1.0, cross);
        else s0 = std::max(0.0, cross);
    } else if (a.y() >= z_c) return 0.0;
    if (!(s1 > s0)) return 0.0;
    const auto at = [&](double s) { return pa(a + s * (b - a)); };
    return (s1 - s0) * length * (at(s0) + 4 * at(0.5 * (s0 + s1)) + at(s1)) / 6;
}

} // namespace

std::optional<RollLoadCase> rollLoadCase(const MotionDef& m)
{
    if (!m.active || !m.file.empty() || (m.roll.empty() && m.sway.empty() && m.heave.empty())) return std::nullopt;
    RollLoadCase c;
    c.centre_m = m.centre_m;
    const auto peak = [](const std::vector<Harmonic>& hs) {  // sum of A omega^2: the bound of the sum
        double a = 0;
        for (const Harmonic& h : hs) a += std::abs(h.amplitude) * std::pow(2 * M_PI / h.period_s, 2);
        return a;
    };
    for (const Harmonic& h : m.roll) c.roll_rad += std::abs(h.amplitude);
    c.accel_rad_s2 = peak(m.roll), c.sway_m_s2 = peak(m.sway), c.heave_m_s2 = peak(m.heave);
    return c;
}

std::optional<RuleComparison> compareWithRule(const ScenarioDef& sc, const World& w, const WallSensors& s)
{
    const Particles& p = w.particles();
    const double g = w.gravity().norm();
    if ((sc.container.type != ContainerType::hold && sc.container.type != ContainerType::box) || !(g > 0) || p.size() == 0) return std::nullopt;
    GravityFrame f;
    f.up = -w.gravity() / g;
    f.across = Vec2(f.up.y(), -f.up.x());
    std::vector<Vec2> at;
    Vec2 centre = Vec2::Zero();
    for (const Vec2& x : p.pos) at.push_back(f.of(x)), centre += x / double(p.size());
    const double diameter = 2.0 * largestRadius(sc.sizes);

    RuleComparison r;
    r.repose_angle_deg = sc.rules.repose_angle_rad / kDeg;
    // rho: the cargo's mass over the section's area below its mean surface, so that rho g z_C
    // carries the cargo's weight.
    double lo = INFINITY, hi = -INFINITY, mass = 0;
    for (size_t i = 0; i < at.size(); ++i) lo = std::min(lo, at[i].x()), hi = std::max(hi, at[i].x()), mass += p.mass[i];
    r.surface_m = surfaceOver(at, p.radius, lo, hi, diameter);
    std::vector<Vec2> outline;
    for (const Vec2& q : currentOutline(sc, w)) outline.push_back(f.of(q));
    r.bulk_density_kg_m3 = mass / (areaBelow(outline, r.surface_m) * sc.sensors.walls.thickness_m);
    r.roll = rollLoadCase(sc.motion);
    r.centre_across_m = f.of(centre).x();
    const Vec2 roll_centre = f.of(sc.motion.centre_m);
    for (size_t k = 0; k < w.walls().size(); ++k) {
        const WallState& ws = w.wallStates()[k];
        const WallProfile prof = s.profile(int(k), w.time());
        PlateRule pr;
        pr.alpha_deg = plateAlpha(ws.a, ws.b, centre, f.up) / kDeg;
        pr.k_c = ruleKc(pr.alpha_deg * kDeg, sc.rules.repose_angle_rad);
        // z_C at the plate's side: the surface over its extent across, one column either side.
        const double ua = f.of(ws.a).x(), ub = f.of(ws.b).x();
        pr.surface_m = surfaceOver(at, p.radius, std::min(ua, ub) - diameter, std::max(ua, ub) + diameter, diameter);
        const Vec2 along = (ws.b - ws.a).normalized();
        double dem = 0, rule = 0;
        for (size_t b = 0; b < prof.centre_m.size(); ++b) {
            const double z = f.up.dot(ws.a + prof.centre_m[b] * along);
            const double pa = std::isfinite(pr.surface_m) && ws.active
                                  ? ruleStaticPa(r.bulk_density_kg_m3, g, pr.k_c, pr.surface_m, z) : 0.0;
            pr.rule_pa.push_back(pa);
            if (!(z < pr.surface_m) || !ws.active) continue;
            pr.bins += 1, dem += prof.normal_pa[b], rule += pa;
            const double ratio = pa > 0 ? prof.normal_pa[b] / pa : NAN;
            if (pa > 0 && (pr.max_ratio_bin < 0 || ratio > pr.max_ratio)) pr.max_ratio = ratio, pr.max_ratio_bin = int(b);
        }
        if (pr.bins > 0) {
            pr.dem_mean_pa = dem / pr.bins, pr.rule_mean_pa = rule / pr.bins;
            if (rule > 0) pr.ratio = dem / rule;
        }
        if (ws.active) {
            const Vec2 a = f.of(ws.a), b = f.of(ws.b);
            pr.rule_force_n_m = forceBelowSurface(a, b, pr.surface_m, [&](const Vec2& x) {
                return ruleStaticPa(r.bulk_density_kg_m3, g, pr.k_c, pr.surface_m, x.y());
            });
            if (r.roll) {
                RollLoadCase c = *r.roll;
                c.centre_m = roll_centre;
                // The rule's axes: y to port (our -x), z up; a_Y is minus the transverse load
                // toward port, a_Z the load downward (both signed so that P_BD grows where they push).
                const auto inertial = [&](const Vec2& x) {
                    const Vec2 load = c.load(g, x);
                    return ruleInertialPa(r.bulk_density_kg_m3, pr.k_c, load.x(), -load.y(), -r.centre_across_m,
                                          -x.x(), pr.surface_m, x.y());
                };
                pr.roll_force_n_m = forceBelowSurface(a, b, pr.surface_m, inertial);
                for (double s_m : prof.centre_m) pr.roll_pa.push_back(inertial(f.of(ws.a + s_m * along)));
            }
        }
        r.plates.push_back(std::move(pr));
    }
    return r;
}

nlohmann::json plateRuleJson(const PlateRule& p, const WallProfile& profile)
{
    const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    nlohmann::json max_bin = nullptr;
    if (p.max_ratio_bin >= 0) {
        const size_t b = size_t(p.max_ratio_bin);
        max_bin = {{"bin", b}, {"centre_m", profile.centre_m[b]}, {"dem_pa", profile.normal_pa[b]},
                   {"rule_pa", p.rule_pa[b]}, {"ratio", p.max_ratio}};
    }
    return {{"alpha_deg", num(p.alpha_deg)}, {"k_c", num(p.k_c)}, {"surface_m", num(p.surface_m)},
            {"bins_below_surface", p.bins}, {"dem_mean_pa", num(p.dem_mean_pa)},
            {"rule_mean_pa", num(p.rule_mean_pa)}, {"ratio", num(p.ratio)}, {"max_ratio_bin", max_bin},
            {"rule_force_n_m", num(p.rule_force_n_m)}, {"roll_force_n_m", num(p.roll_force_n_m)},
            {"roll_pa", p.roll_pa}};
}

nlohmann::json ruleBasisJson(const RuleComparison& r)
{
    nlohmann::json roll = nullptr;
    if (r.roll)
        roll = {{"roll_deg", r.roll->roll_rad / kDeg}, {"angular_acceleration_rad_s2", r.roll->accel_rad_s2},
                {"sway_acceleration_m_s2", r.roll->sway_m_s2}, {"heave_acceleration_m_s2", r.roll->heave_m_s2},
                {"centre_m", {r.roll->centre_m.x(), r.roll->centre_m.y()}}, {"cargo_centre_across_m", r.centre_across_m},
                {"load_case", "the largest roll to port (-x) with the angular acceleration back toward upright, the "
                              "sway and heave accelerations at their largest toward starboard and upward; "
                              "a_Y = -(g sin theta + alpha (z - z_R) + a_sway), a_Z = alpha (y - y_R) + a_heave in "
                              "the rule's axes; inertial pressure f_b rho [0.25 a_Y (y_G - y) + f_dc K_c a_Z (z_C - z)], "
                              "f_b = f_dc = 1"}};
    return {{"roll_load_case", roll},
            {"source", "IACS CSR for Bulk Carriers and Oil Tankers, Pt 1 Ch 4 Sec 6 [2]: static dry bulk "
                       "pressure rho g K_c (z_C - z)"},
            {"repose_angle_deg", r.repose_angle_deg},
            {"bulk_density_kg_m3", std::isfinite(r.bulk_density_kg_m3) ? nlohmann::json(r.bulk_density_kg_m3) : nlohmann::json(nullptr)},
            {"surface_m", r.surface_m},
            {"bulk_density_from", "the cargo's mass over the section's area below surface_m, the mean over columns "
                                  "one largest diameter wide of the highest particle top"}};
}

} // namespace oh
