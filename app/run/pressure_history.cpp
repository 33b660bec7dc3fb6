#include "run/pressure_history.h"

#include <Eigen/QR>
#include <algorithm>
#include <fmt/format.h>
#include <istream>
#include <ostream>

#include "errors.h"

namespace oh {

HarmonicFit fitHarmonics(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1,
                         double period_s)
{
    std::vector<double> tt, yy;
    for (size_t k = 0; k < t.size(); ++k)
        if (t[k] >= t0 && t[k] <= t1) tt.push_back(t[k] - t0), yy.push_back(y[k]);
    HarmonicFit fit;
    fit.samples = int(tt.size());
    if (tt.size() < 8) return fit;
    fit.max = *std::max_element(yy.begin(), yy.end());
    fit.min = *std::min_element(yy.begin(), yy.end());
    if (!(period_s > 0)) {
        double sum = 0;
        for (double v : yy) sum += v;
        fit.mean = sum / double(yy.size());
        return fit;
    }
    if (fit.max == fit.min) {  // a constant (an empty bin): no harmonic, no phase
        fit.mean = fit.max, fit.amplitude_1 = fit.amplitude_2 = 0;
        return fit;
    }
    const double w = 2 * M_PI / period_s;
    Eigen::MatrixXd a(tt.size(), 6);
    Eigen::VectorXd b(tt.size());
    for (size_t k = 0; k < tt.size(); ++k) {
        a.row(Eigen::Index(k)) << 1.0, tt[k], std::sin(w * tt[k]), std::cos(w * tt[k]), std::sin(2 * w * tt[k]),
            std::cos(2 * w * tt[k]);
        b(Eigen::Index(k)) = yy[k];
    }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
    // c_k sin(k w t - phi) = c_k cos(phi) sin(k w t) - c_k sin(phi) cos(k w t)
    fit.mean = c(0) + c(1) * 0.5 * (tt.front() + tt.back());
    fit.amplitude_1 = std::hypot(c(2), c(3));
    fit.amplitude_2 = std::hypot(c(4), c(5));
    fit.phase_1_deg = std::atan2(-c(3), c(2)) * 180 / M_PI;
    return fit;
}

double phaseDifferenceDeg(double a_deg, double b_deg)
{
    double d = std::fmod(a_deg - b_deg, 360.0);
    if (d <= -180) d += 360;
    if (d > 180) d -= 360;
    return d;
}

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// One signal's statistics; its lag behind the reference, deg (0 in phase, 180 in opposition).
nlohmann::json fitJson(const HarmonicFit& f, const HistoryWindow& w)
{
    const double lag = phaseDifferenceDeg(f.phase_1_deg, w.reference_fit.phase_1_deg);
    return {{"mean", number(f.mean)}, {"max", number(f.max)}, {"min", number(f.min)},
            {"half_range", number(0.5 * (f.max - f.min))}, {"amplitude_1", number(f.amplitude_1)},
            {"amplitude_2", number(f.amplitude_2)}, {"lag_deg", number(lag)}};
}

} // namespace

PressureHistory::PressureHistory(const World& world, const WallSensorDef& def)
    : sensors_(world, def), table_({}), last_(world.walls().size())
{
    std::vector<std::string> cols = {"t_from_s", "t_to_s"};
    for (size_t w = 0; w < world.walls().size(); ++w) {
        first_column_.push_back(cols.size());
        const std::string& name = world.walls()[w].name;
        cols.push_back(name + "_n_m");
        const WallProfile p = sensors_.profile(int(w), 0);
        for (size_t k = 0; k < p.centre_m.size(); ++k) cols.push_back(fmt::format("{}_{}_pa", name, k));
    }
    table_ = CsvTable(cols);
}

void PressureHistory::start(double t_s)
{
    sensors_.reset(t_s);
    started_ = true;
    from_s_ = t_s;
}

void PressureHistory::sample(double t_s)
{
    if (!started_ || sensors_.steps() == 0) return;
    std::vector<double> row = {from_s_, t_s};
    for (size_t w = 0; w < last_.size(); ++w) {
        last_[w] = sensors_.profile(int(w), t_s);
        row.push_back(last_[w].normal_force_n);
        row.insert(row.end(), last_[w].normal_pa.begin(), last_[w].normal_pa.end());
    }
    table_.addRow(row);
    start(t_s);  // the next interval
}

std::vector<nlohmann::json> PressureHistory::wallsJson(const HistoryWindow& window) const
{
    const std::vector<std::vector<double>> cols = table_.columnValues();
    std::vector<double> mid(cols[0].size());
    for (size_t k = 0; k < mid.size(); ++k) mid[k] = 0.5 * (cols[0][k] + cols[1][k]);
    std::vector<nlohmann::json> out;
    for (size_t w = 0; w < first_column_.size(); ++w) out.push_back(wallJson(w, cols, mid, window));
    return out;
}

nlohmann::json PressureHistory::wallJson(size_t w, const std::vector<std::vector<double>>& cols,
                                         const std::vector<double>& mid, const HistoryWindow& window) const
{
    auto fit = [&](size_t c) { return fitJson(fitHarmonics(mid, cols[c], window.t0_s, window.t1_s, window.period_s), window); };
    const size_t first = first_column_[w];
    const size_t end = w + 1 < first_column_.size() ? first_column_[w + 1] : cols.size();
    nlohmann::json bins = {{"mean_pa", nlohmann::json::array()}, {"max_pa", nlohmann::json::array()},
                           {"min_pa", nlohmann::json::array()}, {"half_range_pa", nlohmann::json::array()},
                           {"amplitude_1_pa", nlohmann::json::array()}, {"amplitude_2_pa", nlohmann::json::array()},
                           {"lag_deg", nlohmann::json::array()}};
    for (size_t c = first + 1; c < end; ++c) {
        const nlohmann::json f = fit(c);
        for (const char* key : {"mean", "max", "min", "half_range", "amplitude_1", "amplitude_2"})
            bins[std::string(key) + "_pa"].push_back(f[key]);
        bins["lag_deg"].push_back(f["lag_deg"]);
    }
    nlohmann::json plate = fit(first);
    nlohmann::json out;
    for (const auto& [key, value] : plate.items()) out[key == "lag_deg" ? key : key + "_n_m"] = value;
    return {{"plate", out}, {"bins", bins}};
}

nlohmann::json PressureHistory::basisJson(const HistoryWindow& w)
{
    return {{"window_s", {number(w.t0_s), number(w.t1_s)}},
            {"samples", w.reference_fit.samples},
            {"period_s", number(w.period_s)},
            {"reference", w.reference},
            {"reference_amplitude", number(w.reference_fit.amplitude_1)},
            {"definition", "bins.csv: per interval between two series samples, the mean normal pressure of each bin "
                           "and each plate's normal force; over the window (after the motion's fade-in, before its "
                           "fade-out) at the intervals' middles: mean, max, min, half_range = (max - min) / 2, and a "
                           "least-squares fit of mean + creep + harmonics 1 and 2 of the reference's period: amplitude_1, "
                           "amplitude_2, lag_deg = the first harmonic's phase lag behind the reference's "
                           "(0 in phase, 180 in opposition); harmonics null for a motion CSV"}};
}

void PressureHistory::save(std::ostream& out) const
{
    sensors_.save(out);
    const uint64_t rows = table_.rowCount(), bytes = table_.rows().size();
    const uint8_t started = started_;
    for (uint64_t v : {rows, bytes}) out.write(reinterpret_cast<const char*>(&v), sizeof v);
    out.write(table_.rows().data(), std::streamsize(bytes));
    out.write(reinterpret_cast<const char*>(&started), sizeof started);
    out.write(reinterpret_cast<const char*>(&from_s_), sizeof from_s_);
}

void PressureHistory::load(std::istream& in, const std::string& source, size_t bytes_left)
{
    sensors_.load(in, source);
    const auto truncated = [&] { return InputError(fmt::format("{}: truncated pressure history", source)); };
    auto get = [&](auto& v) {
        if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) throw truncated();
    };
    uint64_t rows = 0, bytes = 0;
    get(rows), get(bytes);
    if (bytes > bytes_left) throw truncated();
    std::string body(bytes, '\0');
    if (!in.read(body.data(), std::streamsize(bytes))) throw truncated();
    table_.restoreRows(std::move(body), rows, source + ": pressure history");
    uint8_t started = 0;
    get(started), get(from_s_);
    started_ = started != 0;
}

} // namespace oh
