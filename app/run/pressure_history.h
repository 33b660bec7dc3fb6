#pragma once
// Pressure time histories in a moving hold: bins.csv and each wall's `history` block. From the
// motion's start a WallSensors of its own is observed every step; each series sample closes an
// interval whose mean normal pressure per bin (and the plate's normal force) becomes one row.
// At the end, over the motion's full-amplitude window (after the fade-in, before the fade-out:
// the start-up transient left out), each bin's and each plate's mean, maximum, minimum and half
// range, and the harmonics at the reference motion's frequency (the roll; without one the heave,
// else the sway) with the first one's lag behind the reference.
#include <cmath>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "csv_writer.h"
#include "wall_sensors.h"
#include "world.h"

namespace oh {

/// The least-squares fit y = a + b (t - t0) + sum over k = 1, 2 of c_k sin(k w (t - t0) - phi_k),
/// w = 2 pi / period, over the samples with t0 <= t <= t1 (the linear term takes a slow creep of
/// the packing out, so that it does not leak into the harmonics).
struct HarmonicFit {
    int samples = 0;
    double mean = NAN;         ///< a + b (t1 - t0) / 2: the fitted line's value mid-window
    double max = NAN, min = NAN;
    double amplitude_1 = NAN;  ///< c_1: at the reference's frequency
    double amplitude_2 = NAN;  ///< c_2: at twice it (a symmetric plate under a roll answers there)
    double phase_1_deg = NAN;  ///< phi_1
};

/// Without a period (a motion CSV) only the mean (of the samples), max and min. Fewer than 8
/// samples in the window: samples < 8 and the rest NaN.
HarmonicFit fitHarmonics(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1,
                         double period_s);

/// a - b in degrees, wrapped into (-180, 180].
double phaseDifferenceDeg(double a_deg, double b_deg);

/// The window and the reference that the statistics use.
struct HistoryWindow {
    double t0_s = NAN, t1_s = NAN;  ///< simulated time
    double period_s = NAN;          ///< the reference's longest period; NaN for a motion CSV
    std::string reference;          ///< "roll", "heave" or "sway"
    HarmonicFit reference_fit;      ///< the reference's own fit (its phase is the lags' zero)
};

class PressureHistory {
public:
    PressureHistory(const World& world, const WallSensorDef& def);

    /// Starts the first interval (the motion's start).
    void start(double t_s);
    bool started() const { return started_; }
    /// One step's wall contacts into the current interval.
    void observe(const World& world) { sensors_.observe(world); }
    /// Closes the interval at t_s: one row (none when no step was observed since the last).
    void sample(double t_s);
    /// The means over the interval closed last, wall w (its bins' normal pressure).
    const WallProfile& lastProfile(int w) const { return last_[size_t(w)]; }

    /// bins.csv: t_from_s, t_to_s, then per wall its normal force WALL_n_m and WALL_BIN_pa per bin.
    const CsvTable& table() const { return table_; }
    /// Each wall's `history` block over the window (samples at the intervals' middles), in the
    /// World's order.
    std::vector<nlohmann::json> wallsJson(const HistoryWindow& window) const;
    /// results.pressure_history: the window, the reference and what the numbers are.
    static nlohmann::json basisJson(const HistoryWindow& window);

    void save(std::ostream& out) const;
    /// bytes_left: what the checkpoint holds after this point (a count beyond it is corrupt).
    void load(std::istream& in, const std::string& source, size_t bytes_left);

private:
    /// Wall w's block from the table's columns and the intervals' middles.
    nlohmann::json wallJson(size_t w, const std::vector<std::vector<double>>& cols, const std::vector<double>& mid,
                            const HistoryWindow& window) const;

    WallSensors sensors_;
    CsvTable table_;
    std::vector<WallProfile> last_;
    std::vector<size_t> first_column_;  ///< per wall: its force column in table_
    bool started_ = false;
    double from_s_ = NAN;
};

} // namespace oh
