#include "snapshot.h"

#include <algorithm>
#include <array>
#include <cairo.h>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>

#include "cairo_files.h"
#include "errors.h"

namespace oh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxHeightPx = 16000; ///< below Cairo's 32767 limit, with room to spare

struct Rgb {
    double r, g, b;
};

/// Viridis (matplotlib's values at 11 even stops), interpolated linearly; t in [0, 1].
Rgb viridis(double t)
{
    static const std::array<Rgb, 11> stops = {{{0.267, 0.005, 0.329}, {0.282, 0.141, 0.459},
                                               {0.255, 0.267, 0.529}, {0.208, 0.373, 0.553},
                                               {0.165, 0.471, 0.557}, {0.129, 0.569, 0.549},
                                               {0.133, 0.659, 0.518}, {0.267, 0.749, 0.440},
                                               {0.478, 0.820, 0.318}, {0.741, 0.875, 0.149},
                                               {0.993, 0.906, 0.144}}};
    const double x = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const size_t k = std::min(size_t(x), stops.size() - 2);
    const double f = x - k;
    const Rgb &a = stops[k], &b = stops[k + 1];
    return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

/// The coloured field: a value per particle, its label and range.
struct Field {
    std::vector<double> value;
    std::string label;
    double lo = 0, hi = 1;

    double unit(size_t i) const { return hi > lo ? (value[i] - lo) / (hi - lo) : 0.5; }
};

Field fieldOf(const World& w, const std::string& name)
{
    const Particles& p = w.particles();
    std::function<double(size_t)> value;
    Field f;
    if (name == "speed") {
        f.label = "speed (m/s)";
        value = [&](size_t i) { return p.vel[i].norm(); };
    } else if (name == "contact_count") {
        f.label = "contacts";
        value = [&](size_t i) { return double(p.contact_count[i]); };
    } else if (name == "locked") {
        f.label = "locked (0/1)";
        value = [&](size_t i) { return double(p.locked[i]); };
    } else if (name == "radius") {
        f.label = "radius (m)";
        value = [&](size_t i) { return p.radius[i]; };
    } else if (name == "force") {
        f.label = "contact load (N/m)";
        value = [load = contactLoad(w)](size_t i) { return load[i]; };
    } else {
        throw InputError(fmt::format("snapshot.color_by: unknown field '{}' (allowed: speed, "
                                     "contact_count, locked, radius, force)", name));
    }
    for (size_t i = 0; i < p.size(); ++i) f.value.push_back(value(i));
    if (!f.value.empty() && name != "locked") { // locked keeps 0..1: both states always readable
        f.lo = *std::min_element(f.value.begin(), f.value.end());
        f.hi = *std::max_element(f.value.begin(), f.value.end());
    }
    return f;
}

constexpr double kBarShare = 0.12; ///< the longest pressure bar, as a share of the scene's size

/// Page layout and the world -> pixel map: the view's turn, then y flipped (Cairo's y points down).
struct Frame {
    double width = 0, height = 0; ///< page, px
    double font = 0;              ///< text size, px
    double band = 0;              ///< height of the title and colour bar band at the top, px
    double caption_dy = 0;        ///< the caption line's share of the band, px
    double x0 = 0, y1 = 0;        ///< viewed left and top of the scene, m
    double size_m = 0;            ///< the scene's larger extent before the margins, m
    double scale = 0;             ///< px per m
    double left = 0;              ///< px left of the view
    double cos_a = 1, sin_a = 0;  ///< the view's turn
    Vec2 pivot = Vec2::Zero();

    Vec2 view(const Vec2& x) const
    {
        const Vec2 d = x - pivot;
        return pivot + Vec2(cos_a * d.x() - sin_a * d.y(), sin_a * d.x() + cos_a * d.y());
    }
    double px(double x) const { return left + (x - x0) * scale; }
    double py(double y) const { return band + (y1 - y) * scale; }
    void moveTo(cairo_t* cr, const Vec2& x) const { const Vec2 v = view(x); cairo_move_to(cr, px(v.x()), py(v.y())); }
    void lineTo(cairo_t* cr, const Vec2& x) const { const Vec2 v = view(x); cairo_line_to(cr, px(v.x()), py(v.y())); }
};

Frame layout(const World& w, const SnapshotDef& def)
{
    Frame f;
    f.cos_a = std::cos(def.view_angle_rad), f.sin_a = std::sin(def.view_angle_rad), f.pivot = def.view_pivot_m;
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    auto grow = [&](const Vec2& point, double r) {
        const Vec2 c = f.view(point);
        x0 = std::min(x0, c.x() - r), x1 = std::max(x1, c.x() + r);
        y0 = std::min(y0, c.y() - r), y1 = std::max(y1, c.y() + r);
    };
    for (const WallState& ws : w.wallStates())
        if (ws.active) grow(ws.a, 0), grow(ws.b, 0);
    const Particles& p = w.particles();
    for (size_t i = 0; i < p.size(); ++i) grow(p.pos[i], p.radius[i]);
    if (!(x1 >= x0)) x0 = y0 = 0, x1 = y1 = 1; // nothing to show: an empty unit square
    f.size_m = std::max({x1 - x0, y1 - y0, 1e-9});
    const double margin = (def.wall_pressure.empty() ? 0.04 : 0.04 + kBarShare) * f.size_m;
    x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;

    const int width_px = def.width_px;
    f.width = width_px;
    f.font = std::max(11.0, width_px / 60.0);
    f.caption_dy = def.caption.empty() && def.wall_pressure.empty() ? 0 : 1.4 * f.font;
    f.band = 4.2 * f.font + f.caption_dy;
    f.left = f.font;
    f.scale = (f.width - 2 * f.left) / (x1 - x0);
    // A very tall scene shrinks to fit the height limit rather than fail.
    f.scale = std::min(f.scale, (kMaxHeightPx - f.band - f.font) / (y1 - y0));
    f.x0 = x0, f.y1 = y1;
    f.height = std::ceil(f.band + (y1 - y0) * f.scale + f.font);
    return f;
}

void drawWalls(cairo_t* cr, const World& w, const Frame& f)
{
    cairo_set_source_rgb(cr, 0.12, 0.12, 0.12);
    cairo_set_line_width(cr, std::max(2.0, f.width / 200.0));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const WallState& ws : w.wallStates()) {
        if (!ws.active) continue;
        f.moveTo(cr, ws.a);
        f.lineTo(cr, ws.b);
        cairo_stroke(cr);
    }
}

/// A bar per bin on the wall's far side from the cargo's centre of mass, as long as the bin's
/// normal pressure (the largest of all: kBarShare of the scene). Returns that largest, Pa.
double drawPressureBars(cairo_t* cr, const World& w, const SnapshotDef& def, const Frame& f)
{
    double p_max = 0;
    for (const WallProfile& prof : def.wall_pressure)
        for (double v : prof.normal_pa) p_max = std::max(p_max, v);
    if (!(p_max > 0)) return 0;
    const Particles& p = w.particles();
    Vec2 com = Vec2::Zero();
    double mass = 0;
    for (size_t i = 0; i < p.size(); ++i) com += p.mass[i] * p.pos[i], mass += p.mass[i];
    if (mass > 0) com /= mass;
    cairo_set_line_width(cr, std::max(0.5, f.width / 1500.0));
    for (size_t k = 0; k < def.wall_pressure.size() && k < w.wallStates().size(); ++k) {
        const WallState& ws = w.wallStates()[k];
        const WallProfile& prof = def.wall_pressure[k];
        const double length = (ws.b - ws.a).norm();
        if (!ws.active || !(length > 0)) continue;
        const Vec2 along = (ws.b - ws.a) / length;
        Vec2 out = perp(along);
        if (out.dot(0.5 * (ws.a + ws.b) - com) < 0) out = -out;
        double from = 0;  // bin edges: each centre lies mid-bin (the last bin may be shorter)
        for (size_t b = 0; b < prof.normal_pa.size(); ++b) {
            const double to = 2 * prof.centre_m[b] - from;
            const double bar = kBarShare * f.size_m * prof.normal_pa[b] / p_max;
            if (bar > 0) {
                const Vec2 s0 = ws.a + from * along, s1 = ws.a + to * along;
                f.moveTo(cr, s0);
                f.lineTo(cr, s1);
                f.lineTo(cr, s1 + bar * out);
                f.lineTo(cr, s0 + bar * out);
                cairo_close_path(cr);
                cairo_set_source_rgba(cr, 0.90, 0.45, 0.05, 0.75);
                cairo_fill_preserve(cr);
                cairo_set_source_rgb(cr, 0.45, 0.2, 0.0);
                cairo_stroke(cr);
            }
            from = to;
        }
    }
    return p_max;
}

/// Discs and polygons, filled with their field colour and outlined; a disc also shows a spoke.
void drawParticles(cairo_t* cr, const World& w, const Field& field, const Frame& f)
{
    const Particles& p = w.particles();
    const double thin = std::max(0.5, f.width / 1500.0);
    cairo_set_line_width(cr, thin);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 v = f.view(p.pos[i]);
        const double cx = f.px(v.x()), cy = f.py(v.y()), r = p.radius[i] * f.scale;
        const Rgb c = viridis(field.unit(i));
        cairo_new_path(cr);
        if (p.isDisc(i)) {
            cairo_arc(cr, cx, cy, r, 0, 2 * kPi);
        } else {
            // The vertices turn with the polygon, so its rotation shows without a spoke.
            const int count = p.shapes[p.shape[i]].count;
            for (int k = 0; k < count; ++k) {
                if (k == 0) f.moveTo(cr, p.vertex(i, k));
                else f.lineTo(cr, p.vertex(i, k));
            }
            cairo_close_path(cr);
        }
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_stroke(cr);
        if (!p.isDisc(i)) continue;
        // The radius at the disc's angle: rotation shows as a turning spoke.
        const double spoke = p.angle[i] + std::atan2(f.sin_a, f.cos_a);
        cairo_move_to(cr, cx, cy);
        cairo_line_to(cr, cx + r * std::cos(spoke), cy - r * std::sin(spoke));
        cairo_stroke(cr);
    }
}

/// Touching pairs centre to centre (dark red), wall contacts centre to contact point (black);
/// width proportional to the normal force, the strongest at 0.6 of the mean radius.
void drawForceChains(cairo_t* cr, const World& w, const Frame& f)
{
    const Particles& p = w.particles();
    const ContactList& cl = w.contacts();
    double fn_max = 0, r_sum = 0;
    for (const Contact& c : cl.particle) if (c.touching) fn_max = std::max(fn_max, c.f_n);
    for (const Contact& c : cl.wall) if (c.touching) fn_max = std::max(fn_max, c.f_n);
    if (!(fn_max > 0) || p.size() == 0) return;
    for (double r : p.radius) r_sum += r;
    const double w_max = 0.6 * r_sum / p.size() * f.scale;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    auto chain = [&](const Vec2& a, const Vec2& b, double fn) {
        cairo_set_line_width(cr, std::max(0.3, w_max * fn / fn_max));
        f.moveTo(cr, a);
        f.lineTo(cr, b);
        cairo_stroke(cr);
    };
    cairo_set_source_rgba(cr, 0.75, 0.05, 0.05, 0.9);
    for (const Contact& c : cl.particle)
        if (c.touching) chain(p.pos[c.i], p.pos[c.j], c.f_n);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.9);
    for (const WallContact& c : cl.wall)
        if (c.touching) chain(p.pos[c.i], c.point, c.f_n);
}

/// Title line, the caption, then a horizontal colour bar: "lo [bar] hi  label".
void drawLegend(cairo_t* cr, const World& w, const std::string& caption, const Field& field, const Frame& f)
{
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, f.font);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, f.left, 1.4 * f.font);
    const std::string title = fmt::format("t = {:.4f} s   {} particles   {} touching contacts",
                                          w.time(), w.particles().size(), w.contacts().touchingCount());
    cairo_show_text(cr, title.c_str());
    if (!caption.empty()) {
        cairo_move_to(cr, f.left, 1.4 * f.font + f.caption_dy);
        cairo_show_text(cr, caption.c_str());
    }

    const double bar_y = 2.2 * f.font + f.caption_dy, bar_h = 1.1 * f.font, bar_w = 0.35 * f.width;
    const double text_y = bar_y + 0.85 * f.font;
    const std::string lo = fmt::format("{:.3g}", field.lo), hi = fmt::format("{:.3g}", field.hi);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, lo.c_str(), &ext);
    cairo_move_to(cr, f.left, text_y);
    cairo_show_text(cr, lo.c_str());
    const double bar_x = f.left + ext.x_advance + 0.4 * f.font;

    cairo_pattern_t* ramp = cairo_pattern_create_linear(bar_x, 0, bar_x + bar_w, 0);
    for (int k = 0; k <= 10; ++k) {
        const Rgb c = viridis(k / 10.0);
        cairo_pattern_add_color_stop_rgb(ramp, k / 10.0, c.r, c.g, c.b);
    }
    cairo_rectangle(cr, bar_x, bar_y, bar_w, bar_h);
    cairo_set_source(cr, ramp);
    cairo_fill_preserve(cr);
    cairo_pattern_destroy(ramp);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);

    cairo_move_to(cr, bar_x + bar_w + 0.4 * f.font, text_y);
    cairo_show_text(cr, (hi + "   " + field.label).c_str());
}

void draw(cairo_t* cr, const World& w, const SnapshotDef& def, const Field& field, const Frame& f)
{
    const double p_max = drawPressureBars(cr, w, def, f);
    drawWalls(cr, w, f);
    drawParticles(cr, w, field, f);
    if (def.force_chains) drawForceChains(cr, w, f);
    std::string caption = def.caption;
    if (!def.wall_pressure.empty())
        caption += fmt::format("{}pressure bars: longest {:.4g} kPa", caption.empty() ? "" : "; ", p_max / 1e3);
    drawLegend(cr, w, caption, field, f);
}

} // namespace

std::vector<double> contactLoad(const World& w)
{
    std::vector<double> load(w.particles().size(), 0.0);
    for (const Contact& c : w.contacts().particle) load[c.i] += c.f_n, load[c.j] += c.f_n;
    for (const Contact& c : w.contacts().wall) load[c.i] += c.f_n;
    return load;
}

void renderSnapshot(const World& w, const SnapshotDef& def, const std::string& png_path,
                    const std::string& svg_path)
{
    if (def.width_px < 200 || def.width_px > 16000)
        throw InputError(fmt::format("snapshot.width_px = {}: out of range (allowed: 200 to 16000)",
                                     def.width_px));
    const Field field = fieldOf(w, def.color_by);
    const Frame f = layout(w, def);
    writeCairoPicture(int(f.width), int(f.height), [&](cairo_t* cr) { draw(cr, w, def, field, f); },
                      png_path, svg_path);
}

} // namespace oh
