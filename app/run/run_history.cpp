// The runner's side of the pressure time histories in a moving hold (pressure_history.h): the
// intervals from the motion's start, the cargo in the hold's axes at each sample, the pictures
// at the extremes of the roll, and the statistics over the full-amplitude window.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "atomic_file.h"
#include "run/runner.h"
#include "snapshot.h"

namespace oh {

CargoInHold Runner::cargoInHoldNow() const
{
    const Particles& p = world_->particles();
    const ContainerPose pose = std::isnan(clock_.t0_s) ? ContainerPose() : containerPose(world_->time());
    std::vector<Vec2> pos(p.size());
    for (size_t i = 0; i < p.size(); ++i) pos[i] = pose.toReference(p.pos[i]);
    double x0 = INFINITY, x1 = -INFINITY;  // the walls where they stand upright
    for (const WallDef& w : world_->walls()) x0 = std::min({x0, w.p0.x(), w.p1.x()}), x1 = std::max({x1, w.p0.x(), w.p1.x()});
    return cargoInHold(pos, p.radius, p.mass, x0, x1, surfaceBinM());
}

HistoryWindow Runner::historyWindow() const
{
    const MotionDef& m = sc_.motion;
    HistoryWindow w;
    w.t0_s = clock_.t0_s + m.ramp_s;
    w.t1_s = clock_.t0_s + m.duration_s - m.ramp_s;
    const std::vector<Harmonic>* ref = &m.roll;
    w.reference = "roll";
    if (m.file.empty() && m.roll.empty()) ref = m.heave.empty() ? &m.sway : &m.heave, w.reference = m.heave.empty() ? "sway" : "heave";
    w.period_s = m.file.empty() ? longestPeriod(*ref, {}, {}) : NAN;
    const std::vector<std::vector<double>> cols = history_->table().columnValues();
    std::vector<double> mid(cols[0].size()), value(mid.size());
    for (size_t k = 0; k < mid.size(); ++k) {
        mid[k] = 0.5 * (cols[0][k] + cols[1][k]);
        const MotionState s = motion_.at(mid[k] - clock_.t0_s);
        value[k] = w.reference == "roll" ? s.roll_rad * 180 / M_PI : w.reference == "heave" ? s.offset_m.y() : s.offset_m.x();
    }
    w.reference_fit = fitHarmonics(mid, value, w.t0_s, w.t1_s, w.period_s);
    return w;
}

void Runner::sampleHistory()
{
    if (!history_ || !history_->started()) return;
    const double t = world_->time(), every = sc_.output.series_every_s;
    history_->sample(t);
    if (!sc_.output.pictures) return;
    // A local extreme of the roll on the sample grid, inside the full-amplitude window, at least
    // as large as any before it on that side: the pictures end at the largest roll each way.
    const double start = clock_.t0_s + sc_.motion.ramp_s, end = clock_.t0_s + sc_.motion.duration_s - sc_.motion.ramp_s;
    if (t < start - every || t > end + every) return;
    auto roll = [&](double s) { return motion_.at(s - clock_.t0_s).roll_rad; };
    const double now = roll(t), before = roll(t - every), after = roll(t + every);
    const int side = now > 0 && now >= before && now >= after ? 0 : now < 0 && now <= before && now <= after ? 1 : -1;
    if (side < 0 || std::abs(now) < clock_.roll_extreme_rad[side]) return;
    clock_.roll_extreme_rad[side] = std::abs(now);
    SnapshotDef d;
    d.color_by = sc_.output.color_by;
    d.force_chains = false;
    // The hold as it lies in the seaway: the hold frame's upright walls turned by the roll.
    if (sc_.motion.frame == MotionFrame::hold) d.view_angle_rad = now, d.view_pivot_m = sc_.motion.centre_m;
    for (size_t k = 0; k < world_->walls().size(); ++k) d.wall_pressure.push_back(history_->lastProfile(int(k)));
    d.caption = fmt::format("roll {:+.2f} deg ({} side down), mean pressure over {:.3g} s", now * 180 / M_PI,
                            side == 0 ? "port" : "starboard", every);
    std::filesystem::create_directories(inDir(opt_.out_dir, "pictures"));
    renderSnapshot(*world_, d, inDir(opt_.out_dir, side == 0 ? "pictures/roll_port_down.png" : "pictures/roll_starboard_down.png"), "");
}

void Runner::historyResults(nlohmann::json& walls, nlohmann::json& results) const
{
    if (!history_) return;
    const HistoryWindow window = historyWindow();
    const std::vector<nlohmann::json> history = history_->wallsJson(window);
    for (size_t k = 0; k < walls.size(); ++k) walls[k]["history"] = history[k];
    results["pressure_history"] = PressureHistory::basisJson(window);
    writeFileAtomically(inDir(opt_.out_dir, "bins.csv"), history_->table().str());
}

} // namespace oh
