#include "chart.h"

#include <algorithm>
#include <array>
#include <cairo.h>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "cairo_files.h"

namespace oh {
namespace {

constexpr double kPanelW = 560, kPanelH = 380; ///< px per panel
constexpr double kFont = 13;                     ///< text size, px
constexpr double kMarginL = 72, kMarginR = 16, kMarginT = 30, kMarginB = 46; ///< plot area inside a panel

struct Rgb {
    double r, g, b;
};

/// Matplotlib's tab10, which stays distinguishable for the common forms of colour blindness.
Rgb palette(int k)
{
    static const std::array<Rgb, 10> c = {{{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                                           {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                                           {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                                           {0.090, 0.745, 0.812}}};
    return c[size_t(((k % 10) + 10) % 10)];
}

bool usable(double y, bool log) { return std::isfinite(y) && (!log || y > 0); }

std::pair<double, double> xRange(const ChartPanel& p)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ChartLine& l : p.lines)
        for (size_t k = 0; k < l.x.size(); ++k)
            if (std::isfinite(l.x[k]) && k < l.y.size() && usable(l.y[k], p.y_log))
                lo = std::min(lo, l.x[k]), hi = std::max(hi, l.x[k]);
    for (const ChartSpan& s : p.spans) lo = std::min(lo, s.x0), hi = std::max(hi, s.x1);
    if (!(hi >= lo)) return {0, 1};
    if (hi == lo) return {lo - 0.5 * std::max(1.0, std::abs(lo)), hi + 0.5 * std::max(1.0, std::abs(hi))};
    return {lo, hi};
}

std::string tickText(double v, double step)
{
    if (std::abs(v) < 1e-12 * step) v = 0;
    return fmt::format("{:.{}f}", v, std::max(0, -int(std::floor(std::log10(step) + 1e-9))));
}

void text(cairo_t* cr, double x, double y, const std::string& s, double align_x, double align_y = 0)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, x - align_x * e.x_advance, y + align_y * e.height);
    cairo_show_text(cr, s.c_str());
}

/// One panel with its top-left corner at (ox, oy).
void drawPanel(cairo_t* cr, const ChartPanel& p, double ox, double oy)
{
    const double x0 = ox + kMarginL, x1 = ox + kPanelW - kMarginR;
    const double y0 = oy + kPanelH - kMarginB, y1 = oy + kMarginT; // screen y of the data's lo and hi
    const auto [xlo, xhi] = xRange(p);
    const auto [ylo, yhi] = chartRange(p);
    const auto ty = [&, lo = ylo, hi = yhi](double y) {
        const double u = p.y_log ? (std::log10(y) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (y - lo) / (hi - lo);
        return y0 + u * (y1 - y0);
    };
    const auto tx = [&, lo = xlo, hi = xhi](double x) { return x0 + (x - lo) / (hi - lo) * (x1 - x0); };

    cairo_set_font_size(cr, kFont);
    for (size_t k = 0; k < p.spans.size(); ++k) {
        const ChartSpan& s = p.spans[k];
        cairo_set_source_rgba(cr, 0.5, 0.5, 0.5, k % 2 ? 0.08 : 0.16); // neighbours alternate
        cairo_rectangle(cr, tx(s.x0), y1, tx(s.x1) - tx(s.x0), y0 - y1);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
        cairo_save(cr);
        cairo_rectangle(cr, tx(s.x0), y1, tx(s.x1) - tx(s.x0), y0 - y1);
        cairo_clip(cr);
        cairo_set_font_size(cr, 0.85 * kFont);
        text(cr, tx(s.x0) + 3, y1 + kFont, s.label, 0);
        cairo_restore(cr);
    }

    // Axes, ticks and grid.
    cairo_set_line_width(cr, 1);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
    cairo_stroke(cr);
    const std::vector<double> xt = chartTicks(xlo, xhi, 6);
    for (double v : xt) {
        cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
        cairo_move_to(cr, tx(v), y0), cairo_line_to(cr, tx(v), y1), cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, tx(v), y0 + 1.3 * kFont, tickText(v, xt.size() > 1 ? xt[1] - xt[0] : 1), 0.5);
    }
    if (p.y_log) {
        const int e0 = int(std::floor(std::log10(ylo))), e1 = int(std::ceil(std::log10(yhi)));
        const int every = std::max(1, (e1 - e0 + 5) / 6); // about 6 labelled decades
        for (int e = e0; e <= e1; ++e) {
            const double v = std::pow(10.0, e);
            if ((e - e0) % every) continue;
            if (v < ylo * (1 - 1e-9) || v > yhi * (1 + 1e-9)) continue;
            cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
            cairo_move_to(cr, x0, ty(v)), cairo_line_to(cr, x1, ty(v)), cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, x0 - 4, ty(v), fmt::format("1e{}", e), 1, 0.5);
        }
    } else {
        const std::vector<double> t = chartTicks(ylo, yhi, 6);
        for (double v : t) {
            cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
            cairo_move_to(cr, x0, ty(v)), cairo_line_to(cr, x1, ty(v)), cairo_stroke(cr);
            cairo_set_source_rgb(cr, 0, 0, 0);
            text(cr, x0 - 4, ty(v), tickText(v, t.size() > 1 ? t[1] - t[0] : 1), 1, 0.5);
        }
    }
    text(cr, 0.5 * (x0 + x1), oy + kPanelH - 0.6 * kFont, p.x_label, 0.5);
    cairo_save(cr);
    cairo_translate(cr, ox + 1.2 * kFont, 0.5 * (y0 + y1));
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, p.y_label, 0.5);
    cairo_restore(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    text(cr, x0, oy + 0.6 * kMarginT + 0.5 * kFont, p.title, 0);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

    // The lines, clipped to the plot area.
    cairo_save(cr);
    cairo_rectangle(cr, x0, y1, x1 - x0, y0 - y1);
    cairo_clip(cr);
    for (const ChartLine& l : p.lines) {
        const Rgb c = palette(l.colour);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_set_line_width(cr, 1.8);
        const double dash[] = {6, 4};
        cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
        bool open = false;
        for (size_t k = 0; k < std::min(l.x.size(), l.y.size()); ++k) {
            if (!std::isfinite(l.x[k]) || !usable(l.y[k], p.y_log)) {
                open = false;
                continue;
            }
            if (open) cairo_line_to(cr, tx(l.x[k]), ty(l.y[k]));
            else cairo_move_to(cr, tx(l.x[k]), ty(l.y[k]));
            open = true;
        }
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        if (l.markers)
            for (size_t k = 0; k < std::min(l.x.size(), l.y.size()); ++k)
                if (std::isfinite(l.x[k]) && usable(l.y[k], p.y_log)) {
                    cairo_arc(cr, tx(l.x[k]), ty(l.y[k]), 3, 0, 2 * M_PI);
                    cairo_fill(cr);
                }
    }
    cairo_restore(cr);

    // Legend, top right inside the plot area.
    double ly = y1 + 1.4 * kFont;
    for (const ChartLine& l : p.lines) {
        if (l.label.empty()) continue;
        cairo_text_extents_t e;
        cairo_text_extents(cr, l.label.c_str(), &e);
        const double lx = x1 - e.x_advance - 8;
        cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
        cairo_rectangle(cr, lx - 30, ly - kFont, e.x_advance + 34, 1.3 * kFont);
        cairo_fill(cr);
        const Rgb c = palette(l.colour);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        const double dash[] = {6, 4};
        cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
        cairo_move_to(cr, lx - 26, ly - 0.35 * kFont), cairo_line_to(cr, lx - 6, ly - 0.35 * kFont);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, lx, ly, l.label, 0);
        ly += 1.4 * kFont;
    }
}

} // namespace

std::pair<double, double> chartRange(const ChartPanel& p)
{
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ChartLine& l : p.lines)
        for (double y : l.y)
            if (usable(y, p.y_log)) lo = std::min(lo, y), hi = std::max(hi, y);
    if (!(hi >= lo)) return p.y_log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
    if (p.y_log) return hi > lo ? std::pair{lo, hi} : std::pair{lo / 10, hi * 10};
    if (p.y_from_zero) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
    if (hi == lo) return {lo - 0.5 * std::max(1.0, std::abs(lo)), hi + 0.5 * std::max(1.0, std::abs(hi))};
    const double pad = 0.05 * (hi - lo);
    return {lo == 0 ? lo : lo - pad, hi == 0 ? hi : hi + pad};
}

std::vector<double> chartTicks(double lo, double hi, int target)
{
    if (!(hi > lo) || target < 1) return {lo};
    const double raw = (hi - lo) / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
    std::vector<double> t;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
    return t;
}

void renderCharts(const std::string& heading, const std::vector<ChartPanel>& panels, int columns,
                  const std::string& png_path, const std::string& svg_path)
{
    columns = std::max(1, std::min<int>(columns, int(std::max<size_t>(1, panels.size()))));
    const int rows = int((panels.size() + columns - 1) / columns);
    std::vector<std::string> lines;
    for (size_t a = 0, b; a <= heading.size(); a = b + 1) {
        b = std::min(heading.find('\n', a), heading.size());
        lines.push_back(heading.substr(a, b - a));
    }
    const double top = (1.0 + 1.3 * double(lines.size())) * kFont;
    const int width = int(columns * kPanelW), height = int(top + std::max(1, rows) * kPanelH);
    writeCairoPicture(width, height, [&](cairo_t* cr) {
        cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        cairo_set_font_size(cr, kFont);
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (size_t k = 0; k < lines.size(); ++k) text(cr, kFont, (1.5 + 1.3 * double(k)) * kFont, lines[k], 0);
        for (size_t k = 0; k < panels.size(); ++k)
            drawPanel(cr, panels[k], double(k % columns) * kPanelW, top + double(k / columns) * kPanelH);
    }, png_path, svg_path);
}

} // namespace oh
