#include "run/derived.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact_law/damping.h"
#include "contact_law/hertz.h"
#include "contact_law/restitution.h"
#include "run/forecast.h"
#include "scenario/materials_report.h"
#include "scenario/read_motion.h"

namespace oh {

std::vector<double> columnTops(const std::vector<Vec2>& pos, const std::vector<double>& radius, double x0,
                               double column, int n)
{
    std::vector<double> top(n, -INFINITY);
    for (size_t i = 0; i < pos.size(); ++i) {
        const double x = pos[i].x() - x0;
        if (x < 0 || x > n * column) continue;
        const int k = std::min(n - 1, int(x / column));
        top[k] = std::max(top[k], pos[i].y() + radius[i]);
    }
    return top;
}

std::vector<double> columnTops(const Particles& p, double x0, double column, int n)
{
    return columnTops(p.pos, p.radius, x0, column, n);
}

double surfaceHeight(const World& w, double x0, double x1, double column_m)
{
    const int n = std::max(1, int((x1 - x0) / column_m));
    const std::vector<double> top = columnTops(w.particles(), x0, (x1 - x0) / n, n);
    double sum = 0;
    int used = 0;
    for (double h : top)
        if (std::isfinite(h)) sum += h, ++used;
    return used ? sum / used : NAN;
}

SurfaceFit fitLine(const std::vector<std::pair<double, double>>& pts)
{
    SurfaceFit fit;
    fit.columns = int(pts.size());
    // Fewer than 3 points: the heap has run out (plain discs flow away almost entirely); what
    // is left lies flat on the floor.
    if (pts.size() < 3) {
        fit.angle_deg = 0.0;
        return fit;
    }
    const double m = double(pts.size());
    double sx = 0, sy = 0;
    for (const auto& [x, y] : pts) sx += x, sy += y;
    const double mx = sx / m, my = sy / m;
    double sxx = 0, sxy = 0, syy = 0;  // about the means: no cancellation at large offsets
    for (const auto& [x, y] : pts) sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my), syy += (y - my) * (y - my);
    const double slope = sxy / sxx;
    const double ss = std::max(0.0, syy - slope * sxy);  // residual sum of squares
    const double se_slope = std::sqrt(ss / (m - 2) / sxx);
    fit.angle_deg = -std::atan(slope) * 180.0 / M_PI;
    fit.angle_se_deg = se_slope / (1.0 + slope * slope) * 180.0 / M_PI;
    fit.residual_m = std::sqrt(ss / m);
    fit.r_squared = syy > 0 ? 1.0 - ss / syy : NAN;
    return fit;
}

namespace {

/// The heap's extent in x, and the flank: that extent less `trim` of it at each end.
struct Flank {
    double lo = INFINITY, hi = -INFINITY, a = NAN, b = NAN;
};

Flank flankOf(const Particles& p, double trim)
{
    Flank f;
    for (const Vec2& x : p.pos) f.lo = std::min(f.lo, x.x()), f.hi = std::max(f.hi, x.x());
    f.a = f.lo + trim * (f.hi - f.lo), f.b = f.hi - trim * (f.hi - f.lo);
    return f;
}

} // namespace

SurfaceFit fitSurface(const Particles& p, double column_m, double trim)
{
    const Flank f = flankOf(p, trim);
    const int n = std::max(1, int(std::ceil((f.hi - f.lo) / column_m)));
    const std::vector<double> top = columnTops(p, f.lo, column_m, n);
    std::vector<std::pair<double, double>> pts;
    for (int k = 0; k < n; ++k) {
        const double x = f.lo + (k + 0.5) * column_m;
        if (std::isfinite(top[k]) && x >= f.a && x <= f.b) pts.emplace_back(x, top[k]);
    }
    SurfaceFit fit = fitLine(pts);
    fit.x0_m = f.a, fit.x1_m = f.b;
    return fit;
}

SurfaceFit fitSurfaceSampled(const Particles& p, double diameter_m, double trim)
{
    const Flank f = flankOf(p, trim);
    std::vector<std::pair<double, double>> pts;
    for (int k = 0; f.a + k * diameter_m <= f.b; ++k) {
        const double x = f.a + k * diameter_m;
        double top = -INFINITY;
        for (size_t i = 0; i < p.size(); ++i)
            if (std::abs(p.pos[i].x() - x) <= diameter_m) top = std::max(top, p.pos[i].y() + p.radius[i]);
        if (std::isfinite(top)) pts.emplace_back(x, top);
    }
    SurfaceFit fit = fitLine(pts);
    fit.x0_m = f.a, fit.x1_m = f.b;
    return fit;
}

namespace {

/// Hertz has no constant K_n: the moduli replace the linear stiffnesses, and the law's
/// restitution is the e of hertz.h's damping (exact for a head-on impact; tested).
void hertzDerived(const ScenarioDef& s, const ContactLaw& law, nlohmann::json& out)
{
    for (const char* k : {"k_n_particle_n_m", "k_n_wall_n_m", "k_t_particle_n_m", "stiffness_ratio", "c_n_lightest_pair_n_s_m",
                          "c_t_lightest_pair_n_s_m"})
        out.erase(k);
    out["e_star_particle_pa"] = law.e_star_pp;
    out["e_star_wall_pa"] = law.e_star_pw;
    out["g_star_particle_pa"] = law.g_star_pp;
    out["g_star_wall_pa"] = law.g_star_pw;
    out["impact_velocity_m_s"] = law.impact_velocity_m_s;
    out["restitution_of_law"] = hertzRestitution(law.zeta_n);
    out["sensors_thickness_m"] = s.sensors.walls.thickness_m;
}

} // namespace

nlohmann::json derivedJson(const ScenarioDef& s, const World& w)
{
    const Particles& p = w.particles();
    const ContactLaw& law = w.law();
    const auto [m_min, m_max] = std::minmax_element(p.mass.begin(), p.mass.end());
    const double k_t = law.kappa * law.k_n_pp;
    const double m_eff = reducedMass(*m_min, *m_min);
    double m_lim_min = INFINITY, m_lim_max = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const double m = w.rotationLimit(i);
        m_lim_min = std::min(m_lim_min, m), m_lim_max = std::max(m_lim_max, m);
    }
    const int n_total = scenarioParticleCount(s);
    const double mean_mass = s.world.material.density_kg_m3 * M_PI * meanSquaredRadius(s.sizes);
    const double pour = pourDurationS(s, n_total);
    const double sim_max = simulatedAtMostS(s, n_total);
    nlohmann::json out = {
        {"body", nameOf(s.shapes.body)},
        {"contact_laws", fmt::format("normal {}, damping {}, tangential {}, rolling {}", s.world.contact.normal,
                                     s.world.contact.damping, s.world.contact.tangential, s.world.contact.rolling)},
        {"particles", n_total},
        {"particles_at_start", s.fill.method == FillMethod::pour ? nlohmann::json(0) : nlohmann::json(p.size())},
        {"pour_duration_s", pour},
        {"total_mass_kg_m", s.fill.method == FillMethod::pour ? n_total * mean_mass : w.totalMass()},
        {"particle_mass_kg_m", {*m_min, *m_max}},
        {"k_n_particle_n_m", law.k_n_pp},
        {"k_n_wall_n_m", law.k_n_pw},
        {"k_t_particle_n_m", k_t},
        {"stiffness_ratio", law.kappa},
        {"damping_ratio_normal", law.zeta_n},
        {"damping_ratio_tangential", law.zeta_t},
        {"restitution_of_law", clampedRestitution(law.zeta_n)},
        {"c_n_lightest_pair_n_s_m", dashpotCoefficient(law.zeta_n, m_eff, law.k_n_pp)},
        {"c_t_lightest_pair_n_s_m", dashpotCoefficient(law.zeta_t, m_eff, k_t)},
        {"friction_particle", law.mu_pp},
        {"friction_wall", law.mu_pw},
        {"rolling_model", s.world.contact.rolling},
        {"m_lim_n_m_m", {std::isfinite(m_lim_min) ? m_lim_min : 0.0, m_lim_max}},
        {"time_step_s", w.timeStep()},
        {"critical_time_step_s", w.timeStepLimit().critical_s},
        {"critical_normal_s", w.timeStepLimit().normal_s},
        {"critical_tangential_s", std::isfinite(w.timeStepLimit().tangential_s) ? nlohmann::json(w.timeStepLimit().tangential_s) : nlohmann::json("none")},
        {"critical_set_by", w.timeStepLimit().governing},
        {"simulated_time_at_most_s", sim_max},
        {"steps_at_most", sim_max / w.timeStep()},
    };
    if (s.motion.active) out["motion"] = motionScales(s.motion);
    if (!s.world.materials.empty()) out["material_pairs"] = pairTableJson(s, law);
    if (law.normal == NormalModel::hertz) hertzDerived(s, law, out);
    return out;
}

} // namespace oh
