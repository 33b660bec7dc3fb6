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

/// Page layout and the world -> pixel map (y flipped: Cairo's y points down).
struct Frame {
    double width = 0, height = 0; ///< page, px
    double font = 0;              ///< text size, px
    double band = 0;              ///< height of the title and colour bar band at the top, px
    double x0 = 0, y1 = 0;        ///< world left and top of the view, m
    double scale = 0;             ///< px per m
    double left = 0;              ///< px left of the view

    double px(double x) const { return left + (x - x0) * scale; }
    double py(double y) const { return band + (y1 - y) * scale; }
};

Frame layout(const World& w, int width_px)
{
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    auto grow = [&](const Vec2& c, double r) {
        x0 = std::min(x0, c.x() - r), x1 = std::max(x1, c.x() + r);
        y0 = std::min(y0, c.y() - r), y1 = std::max(y1, c.y() + r);
    };
    for (const WallState& ws : w.wallStates())
        if (ws.active) grow(ws.a, 0), grow(ws.b, 0);
    const Particles& p = w.particles();
    for (size_t i = 0; i < p.size(); ++i) grow(p.pos[i], p.radius[i]);
    if (!(x1 >= x0)) x0 = y0 = 0, x1 = y1 = 1; // nothing to show: an empty unit square
    const double margin = 0.04 * std::max({x1 - x0, y1 - y0, 1e-9});
    x0 -= margin, x1 += margin, y0 -= margin, y1 += margin;

    Frame f;
    f.width = width_px;
    f.font = std::max(11.0, width_px / 60.0);
    f.band = 4.2 * f.font;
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
        cairo_move_to(cr, f.px(ws.a.x()), f.py(ws.a.y()));
        cairo_line_to(cr, f.px(ws.b.x()), f.py(ws.b.y()));
        cairo_stroke(cr);
    }
}

/// Discs and polygons, filled with their field colour and outlined; a disc also shows a spoke.
void drawParticles(cairo_t* cr, const World& w, const Field& field, const Frame& f)
{
    const Particles& p = w.particles();
    const double thin = std::max(0.5, f.width / 1500.0);
    cairo_set_line_width(cr, thin);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (size_t i = 0; i < p.size(); ++i) {
        const double cx = f.px(p.pos[i].x()), cy = f.py(p.pos[i].y()), r = p.radius[i] * f.scale;
        const Rgb c = viridis(field.unit(i));
        cairo_new_path(cr);
        if (p.isDisc(i)) {
            cairo_arc(cr, cx, cy, r, 0, 2 * kPi);
        } else {
            // The vertices turn with the polygon, so its rotation shows without a spoke.
            const int count = p.shapes[p.shape[i]].count;
            for (int k = 0; k < count; ++k) {
                const Vec2 v = p.vertex(i, k);
                if (k == 0) cairo_move_to(cr, f.px(v.x()), f.py(v.y()));
                else cairo_line_to(cr, f.px(v.x()), f.py(v.y()));
            }
            cairo_close_path(cr);
        }
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        cairo_stroke(cr);
        if (!p.isDisc(i)) continue;
        // The radius at the disc's angle: rotation shows as a turning spoke.
        cairo_move_to(cr, cx, cy);
        cairo_line_to(cr, cx + r * std::cos(p.angle[i]), cy - r * std::sin(p.angle[i]));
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
        cairo_move_to(cr, f.px(a.x()), f.py(a.y()));
        cairo_line_to(cr, f.px(b.x()), f.py(b.y()));
        cairo_stroke(cr);
    };
    cairo_set_source_rgba(cr, 0.75, 0.05, 0.05, 0.9);
    for (const Contact& c : cl.particle)
        if (c.touching) chain(p.pos[c.i], p.pos[c.j], c.f_n);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.9);
    for (const Contact& c : cl.wall)
        if (c.touching) chain(p.pos[c.i], c.point, c.f_n);
}

/// Title line, then a horizontal colour bar: "lo [bar] hi  label".
void drawLegend(cairo_t* cr, const World& w, const Field& field, const Frame& f)
{
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, f.font);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, f.left, 1.4 * f.font);
    const std::string title = fmt::format("t = {:.4f} s   {} particles   {} touching contacts",
                                          w.time(), w.particles().size(), w.contacts().touchingCount());
    cairo_show_text(cr, title.c_str());

    const double bar_y = 2.2 * f.font, bar_h = 1.1 * f.font, bar_w = 0.35 * f.width;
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
    drawWalls(cr, w, f);
    drawParticles(cr, w, field, f);
    if (def.force_chains) drawForceChains(cr, w, f);
    drawLegend(cr, w, field, f);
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
    const Frame f = layout(w, def.width_px);
    writeCairoPicture(int(f.width), int(f.height), [&](cairo_t* cr) { draw(cr, w, def, field, f); },
                      png_path, svg_path);
}

} // namespace oh
