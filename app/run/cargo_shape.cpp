#include "run/cargo_shape.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "run/derived.h"

namespace oh {
namespace {

double binCentre(const SurfaceProfile& s, size_t k) { return s.x0_m + (double(k) + 0.5) * s.bin_m; }

/// The fit over bins [from, to] (inclusive), the trimmed middle of the side.
SurfaceFit sideFit(const SurfaceProfile& s, size_t from, size_t to)
{
    const double a = binCentre(s, from), b = binCentre(s, to), cut = kSideTrim * std::abs(b - a);
    std::vector<std::pair<double, double>> pts;
    for (size_t k = std::min(from, to); k <= std::max(from, to); ++k) {
        const double x = binCentre(s, k);
        if (std::isfinite(s.top_m[k]) && x >= std::min(a, b) + cut && x <= std::max(a, b) - cut) pts.emplace_back(x, s.top_m[k]);
    }
    return fitLine(pts);
}

/// The first and last bins holding particles ({n, n} when none does).
std::pair<size_t, size_t> occupiedBins(const SurfaceProfile& s)
{
    size_t first = 0, last = s.top_m.size();
    while (first < last && !std::isfinite(s.top_m[first])) ++first;
    while (last > first && !std::isfinite(s.top_m[last - 1])) --last;
    return first < last ? std::pair(first, last - 1) : std::pair(s.top_m.size(), s.top_m.size());
}

} // namespace

SurfaceProfile surfaceProfile(const std::vector<Vec2>& pos, const std::vector<double>& radius, double x0_m, double x1_m,
                              double bin_m)
{
    SurfaceProfile s;
    s.x0_m = x0_m, s.bin_m = bin_m;
    s.top_m = columnTops(pos, radius, x0_m, bin_m, std::max(1, int(std::ceil((x1_m - x0_m) / bin_m))));
    return s;
}

SurfaceProfile surfaceProfile(const Particles& p, double x0_m, double x1_m, double bin_m)
{
    return surfaceProfile(p.pos, p.radius, x0_m, x1_m, bin_m);
}

CargoShape cargoShape(const Particles& p, const SurfaceProfile& s)
{
    CargoShape c;
    c.bin_m = s.bin_m;
    Vec2 moment = Vec2::Zero();
    for (size_t i = 0; i < p.size(); ++i) c.mass_kg_m += p.mass[i], moment += p.mass[i] * p.pos[i];
    if (c.mass_kg_m > 0) c.com_x_m = moment.x() / c.mass_kg_m, c.com_y_m = moment.y() / c.mass_kg_m;
    const auto peak = std::max_element(s.top_m.begin(), s.top_m.end());
    if (peak == s.top_m.end() || !std::isfinite(*peak)) return c;
    const size_t k = size_t(peak - s.top_m.begin());
    const auto [first, last] = occupiedBins(s);
    c.peak_x_m = binCentre(s, k), c.peak_top_m = *peak;
    const SurfaceFit left = sideFit(s, first, k), right = sideFit(s, k, last);
    // Fewer than 3 bins do not make a side (fitLine calls that a run-out heap, 0 deg): NaN.
    c.points_left = left.columns, c.points_right = right.columns;
    c.angle_left_deg = left.columns >= 3 ? -left.angle_deg : NAN;
    c.angle_right_deg = right.columns >= 3 ? right.angle_deg : NAN;
    return c;
}

CargoInHold cargoInHold(const std::vector<Vec2>& pos, const std::vector<double>& radius,
                        const std::vector<double>& mass, double x0_m, double x1_m, double bin_m)
{
    CargoInHold c;
    double total = 0;
    Vec2 moment = Vec2::Zero();
    for (size_t i = 0; i < pos.size(); ++i) total += mass[i], moment += mass[i] * pos[i];
    if (total > 0) c.com_x_m = moment.x() / total, c.com_y_m = moment.y() / total;
    const SurfaceProfile s = surfaceProfile(pos, radius, x0_m, x1_m, bin_m);
    const auto [first, last] = occupiedBins(s);
    if (first == s.top_m.size() || last - first < 2) return c;
    const SurfaceFit fit = sideFit(s, first, last);
    if (fit.columns >= 3) c.surface_angle_deg = -fit.angle_deg;
    return c;
}

nlohmann::json cargoJson(const CargoShape& c)
{
    return {{"mass_kg_m", c.mass_kg_m},
            {"centre_of_mass_m", {c.com_x_m, c.com_y_m}},
            {"peak_m", {c.peak_x_m, c.peak_top_m}},
            {"angle_left_deg", c.angle_left_deg},
            {"angle_right_deg", c.angle_right_deg},
            {"angle_deg", 0.5 * (c.angle_left_deg + c.angle_right_deg)},
            {"points", {c.points_left, c.points_right}},
            {"bin_m", c.bin_m}};
}

std::string surfaceCsvRows(const std::string& state, const SurfaceProfile& s)
{
    std::string out;
    for (size_t k = 0; k < s.top_m.size(); ++k)
        if (std::isfinite(s.top_m[k])) out += fmt::format("{},{:.17g},{:.17g}\n", state, binCentre(s, k), s.top_m[k]);
    return out;
}

} // namespace oh
