#pragma once
// Line charts drawn with Cairo: panels of x-y lines with axes, ticks, a legend and shaded spans,
// laid out in a grid and written as PNG and SVG (cairo_files.h). The run's pressure and series
// pictures are built from these (app/run/run_figures.cpp).
#include <string>
#include <vector>

namespace oh {

struct ChartLine {
    std::vector<double> x, y;  ///< non-finite points (and y <= 0 on a log axis) break the line
    std::string label;         ///< legend entry; empty: none
    int colour = 0;            ///< index into a fixed qualitative palette (wraps)
    bool dashed = false;
    bool markers = false;      ///< a dot at every point (binned data)
};

/// A shaded band across the panel's height, e.g. a phase of the run, labelled at its top.
struct ChartSpan {
    double x0 = 0, x1 = 0;
    std::string label;
};

struct ChartPanel {
    std::string title, x_label, y_label;
    bool y_log = false;
    bool y_from_zero = true;   ///< linear axis: include 0 in the y range
    std::vector<ChartLine> lines;
    std::vector<ChartSpan> spans;
};

/// The y range a panel's axis spans: the data's, widened to include 0 (linear, y_from_zero)
/// and to a non-empty interval. Returns {lo, hi}; {0, 1} without data.
std::pair<double, double> chartRange(const ChartPanel& p);

/// "Nice" tick values (1, 2 or 5 times a power of ten) covering [lo, hi], about `target` of them.
std::vector<double> chartTicks(double lo, double hi, int target);

/// Draws the panels in a grid of `columns` under a heading ('\n' breaks its lines); png or svg path may be empty.
/// Throws OutputError when a file cannot be written.
void renderCharts(const std::string& heading, const std::vector<ChartPanel>& panels, int columns,
                  const std::string& png_path, const std::string& svg_path);

} // namespace oh
