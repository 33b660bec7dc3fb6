#include "run/runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>

#include "atomic_file.h"
#include "errors.h"
#include "motion/motion_frames.h"
#include "scenario/read_motion.h"
#include "run/energy_report.h"
#include "run/forecast.h"
#include "run/progress.h"
#include "run/take_out.h"
#include "run/tilt_schedule.h"
#include "time_step.h"

namespace oh {
namespace {

double wallClock()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::vector<std::string> seriesColumns(const World& w, bool motion, bool shift, bool energy)
{
    std::vector<std::string> cols = {"t_s", "kinetic_energy_j_m", "contacts", "particles", "phase"};
    for (const WallDef& wd : w.walls()) {
        cols.push_back(wd.name + "_fx_n_m");
        cols.push_back(wd.name + "_fy_n_m");
    }
    if (motion)
        for (const char* c : {"roll_deg", "sway_m", "heave_m", "hold_ay_m_s2", "hold_az_m_s2", "cargo_x_m", "cargo_y_m",
                              "surface_angle_deg"})
            cols.push_back(c);
    if (shift) cols.insert(cols.end(), {"tilt_deg", "shift_moved_fraction"});
    if (energy) cols.insert(cols.end(), energySeriesColumns().begin(), energySeriesColumns().end());
    return cols;
}

/// A pour's World starts with its first batch; its time step is set by the lightest particle
/// the pour can bring, not by that batch.
std::unique_ptr<World> pourWorld(const ScenarioDef& sc, PourState& pour)
{
    WorldDef def = sc.world;
    def.time_step_s = chooseTimeStep(def.time_step_s, def.time_step_safety,
                                     criticalTimeStep(scenarioLaw(sc), pourSizeSample(sc), wallMaterials(containerWalls(sc))));
    std::vector<WallState> walls;
    for (const WallDef& w : containerWalls(sc)) walls.push_back(wallStateAt(w, 0.0));
    pour = startPour(sc, 0.0);
    Particles first = pourBatch(sc, pour, Particles(), walls);
    if (first.size() == 0)
        throw InputError(fmt::format("{}: pour.spout: no free place for a particle in the spout's mouth at the start "
                                     "(a wall crosses it? move pour.spout or narrow pour.width)", sc.file));
    return std::make_unique<World>(def, std::move(first), containerWalls(sc));
}

} // namespace

Particles layerOf(const Particles& all, int k, int n)
{
    const size_t begin = all.size() * size_t(k) / size_t(n), end = all.size() * size_t(k + 1) / size_t(n);
    Particles p;
    for (size_t i = begin; i < end; ++i) p.appendFrom(all, i);
    return p;
}

Runner::Runner(ScenarioDef scenario, RunOptions opt) : Runner(std::move(scenario), std::move(opt), true) {}

Runner Runner::resume(ScenarioDef scenario, RunOptions opt) { return Runner(std::move(scenario), std::move(opt), false); }

Runner::Runner(ScenarioDef scenario, RunOptions opt, bool fresh)
    : sc_(std::move(scenario)), opt_(std::move(opt)),
      all_sites_(sc_.fill.method == FillMethod::pour ? Particles() : scenarioParticles(sc_)), series_({}),
      shift_(sc_.shift.criterion)
{
    sc_.world.threads = opt_.threads;
    sc_.world.energy_balance = sc_.output.energy;
    const bool layered = sc_.fill.method == FillMethod::layers;
    const int layers = fillLayers();
    if (sc_.fill.method == FillMethod::pour) world_ = pourWorld(sc_, clock_.pour);
    else world_ = std::make_unique<World>(sc_.world, layered ? layerOf(all_sites_, 0, layers) : all_sites_,
                                          containerWalls(sc_));
    for (const EventDef& e : sc_.procedure.events)
        if (e.trim()) trims_.push_back(e);
    std::stable_sort(trims_.begin(), trims_.end(), [](const EventDef& a, const EventDef& b) { return a.at_s < b.at_s; });
    sensors_ = std::make_unique<WallSensors>(*world_, sc_.sensors.walls);
    if (sc_.motion.active) history_ = std::make_unique<PressureHistory>(*world_, sc_.sensors.walls);
    series_ = CsvTable(seriesColumns(*world_, sc_.motion.active, sc_.shift.detect, sc_.output.energy));
    // A run killed while writing leaves NAME.tmp.PID beside its files: never results, so gone.
    removeTemporaries(opt_.out_dir);
    if (fresh) {
        clock_.forecast = opt_.forecast;
        std::error_code ec;
        std::filesystem::create_directories(opt_.out_dir, ec);
        if (ec) throw InputError(fmt::format("--out {}: cannot create the run folder ({})", opt_.out_dir, ec.message()));
        writePage(); // to watch the frames come in (reload), before run.js is written at the end
        if (sc_.procedure.start_from.empty()) sampleSeries();  // else the fill's rows come with its state
        else startFromFill();
        if (sc_.motion.active && !opt_.quiet) {
            const nlohmann::json m = motionScales(sc_.motion);
            fmt::print(stderr, "motion ({} frame, scale {:.6g}): full scale {}, model scale {}\n", nameOf(sc_.motion.frame),
                       sc_.motion.scale, m["full_scale"].dump(), m["model_scale"].dump());
        }
    } else {
        readCheckpoint();
    }
}

int Runner::run()
{
    session_start_wall_ = wallClock();
    session_start_steps_ = clock_.steps_run;
    const double wall_before = clock_.wall_seconds, cpu_before = clock_.cpu_seconds, cpu_start = processCpuSeconds();
    while (clock_.phase != Phase::done) {
        if ((opt_.stop && opt_.stop->load()) || world_->time() >= opt_.stop_at_s) {
            clock_.wall_seconds = wall_before + wallClock() - session_start_wall_;
            clock_.cpu_seconds = cpu_before + processCpuSeconds() - cpu_start;
            writeCheckpoint();
            if (!opt_.quiet) finishProgressLine();
            fmt::print(stderr, "stopped at t = {:.4f} s (step {}); checkpoint written. Continue with: orehold resume {}\n",
                       world_->time(), world_->stepCount(), opt_.out_dir);
            return exit_interrupted;
        }
        stepOnce();
        if ((clock_.steps_run & 255) == 0) {
            clock_.wall_seconds = wall_before + wallClock() - session_start_wall_;
            clock_.cpu_seconds = cpu_before + processCpuSeconds() - cpu_start;
            progress(false);
        }
    }
    clock_.wall_seconds = wall_before + wallClock() - session_start_wall_;
    clock_.cpu_seconds = cpu_before + processCpuSeconds() - cpu_start;
    progress(true);
    if (!opt_.quiet) finishProgressLine();
    bool all_passed = true;
    for (const ExpectOutcome& o : writeResults()) {
        fmt::print("{}\n", describe(o));
        all_passed &= o.passed;
    }
    return all_passed ? 0 : kExpectationFailedExit;
}

void Runner::stepOnce()
{
    applyGravityTilt();
    applyWallTilt();
    if (pouring() && world_->time() >= clock_.pour.next_batch_s - 0.5 * world_->timeStep()) pourNextBatch();
    applyMotion();
    world_->step();
    ++clock_.steps_run;
    clock_.particle_steps += double(world_->particles().size());
    if (clock_.phase == Phase::measure) sensors_->observe(*world_);
    if (history_ && history_->started()) history_->observe(*world_);
    // Every step, so that when a particle leaves does not depend on output.series_every.
    removeSunkParticles();
    if (clock_.phase == Phase::main) applyTrims();
    if (sc_.shift.detect) sampleShift();
    const double t = world_->time(), half = 0.5 * world_->timeStep();
    if (t >= clock_.next_series_s - half) sampleSeries();
    if (t >= clock_.next_check_s - half) {
        clock_.next_check_s += sc_.procedure.settle_check_s;
        phaseLogic();
    }
    outputsDue(t);
}

void Runner::outputsDue(double t)
{
    const double half = 0.5 * world_->timeStep();
    if (sc_.output.frame_every_s > 0 && t >= clock_.next_frame_s - half) writeFrame();
    if (sc_.output.checkpoint_every_s > 0 && t >= clock_.next_checkpoint_s - half) {
        if (clock_.next_checkpoint_s > 0) writeCheckpoint();
        clock_.next_checkpoint_s += sc_.output.checkpoint_every_s;
    }
}

bool Runner::settledNow() const
{
    const ProcedureDef& p = sc_.procedure;
    const double age = world_->time() - clock_.phase_start_s;
    return age >= p.settle_min_s && world_->kineticEnergy() / double(world_->particles().size()) < p.settle_energy_j_m;
}

/// Ends a settle phase when the criterion holds or settle_max ran out; true when it ended.
bool Runner::settlePhaseOver()
{
    const bool timeout = world_->time() - clock_.phase_start_s >= sc_.procedure.settle_max_s;
    const bool settled = settledNow();
    if (!settled && !timeout) return false;
    SettleRecord r;
    r.layer = clock_.phase == Phase::final_settle ? -1 : sc_.fill.method == FillMethod::layers ? clock_.layers_added : 0;
    r.settled = settled;
    r.start_s = clock_.phase_start_s;
    r.duration_s = world_->time() - clock_.phase_start_s;
    r.kinetic_energy_per_particle_j_m = world_->kineticEnergy() / double(world_->particles().size());
    if (!settled) {
        r.left = energyHolders(world_->particles(), kHeldEnergyShare);
        if (!opt_.quiet) {
            finishProgressLine();
            fmt::print(stderr, "{}\n", unsettledMessage(r, sc_.procedure.settle_energy_j_m));
        }
    }
    settle_records_.push_back(r);
    return true;
}

void Runner::phaseLogic()
{
    const double t = world_->time();
    switch (clock_.phase) {
    case Phase::fill:
        if (pouring() || !settlePhaseOver()) return;
        if (sc_.fill.method == FillMethod::layers && clock_.layers_added < fillLayers()) {
            addNextLayer();
            clock_.phase_start_s = t;
        } else {
            clock_.t0_s = t;
            clock_.after_fill = cargoNow(fill_profile_);
            if (sc_.output.fill_state) writeFillState();
            beginMain(t);
        }
        return;
    case Phase::main:
        if (t < clock_.main_end_s - 0.5 * world_->timeStep()) return;
        clock_.phase_start_s = t;
        if (sc_.procedure.end == ProcedureEnd::settled) clock_.phase = Phase::final_settle;
        else startMeasure();
        return;
    case Phase::final_settle:
        if (settlePhaseOver()) startMeasure();
        return;
    case Phase::measure:
        if (t >= clock_.phase_start_s + sc_.sensors.window_s - 0.5 * world_->timeStep()) clock_.phase = Phase::done;
        return;
    case Phase::done:
        return;
    }
}

void Runner::beginMain(double t)
{
    applyEvents(t);
    if (history_) history_->start(t);
    clock_.phase = Phase::main;
}

void Runner::startMeasure()
{
    clock_.phase = Phase::measure;
    clock_.phase_start_s = world_->time();
    sensors_->reset(world_->time());
    if (sc_.sensors.window_s == 0) clock_.phase = Phase::done;
}

void Runner::applyEvents(double t0)
{
    double end = t0;
    for (const EventDef& e : sc_.procedure.events) {
        if (const RemoveWallEvent* r = e.removal()) {
            for (size_t w = 0; w < world_->walls().size(); ++w) {
                if (world_->walls()[w].name != r->wall) continue;
                WallMotionDef m = world_->walls()[w].motion;
                m.removed_at_s = t0 + e.at_s;
                world_->setWallMotion(int(w), m);
            }
            end = std::max(end, t0 + e.at_s);
        } else {
            end = std::max(end, t0 + e.endS());
        }
    }
    if (sc_.motion.active) {
        motion_ = shipMotion(sc_.motion);
        end = std::max(end, t0 + motion_.duration());
        if (sc_.motion.frame == MotionFrame::inertial)
            for (size_t w = 0; w < world_->walls().size(); ++w) {
                WallMotionDef m = world_->walls()[w].motion;
                m.pivot = sc_.motion.centre_m;
                m.rigid = [motion = motion_, t0](double t) { return inertialPose(motion, t0, t); };
                world_->setWallMotion(int(w), m);
            }
    }
    gravity_tilt_ = tiltSchedule(sc_, t0, TiltMethod::gravity);  // once: applyGravityTilt runs every step
    const TiltSchedule& tilt = wall_tilt_ = tiltSchedule(sc_, t0, TiltMethod::walls);
    if (!tilt.time_s.empty())
        for (size_t w = 0; w < world_->walls().size(); ++w) {
            WallMotionDef m = world_->walls()[w].motion;
            m.pivot = tilt.pivot;
            m.schedule_time_s = tilt.time_s;
            m.schedule_angle_rad = tilt.angle_rad;
            world_->setWallMotion(int(w), m);
        }
    clock_.main_end_s = end + sc_.procedure.run_after_s;
}

void Runner::applyGravityTilt()
{
    if (gravity_tilt_.time_s.empty()) return;
    world_->setGravity(gravityInTiltedHold(sc_.world.gravity_m_s2, gravity_tilt_.angleAt(world_->time() + world_->timeStep())));
}

void Runner::applyWallTilt()
{
    // Derived from the schedule at the step's end, as the walls' own rate: a resumed run needs
    // nothing saved.
    if (!wall_tilt_.time_s.empty()) world_->setLockedSpin(wall_tilt_.rateAt(world_->time() + world_->timeStep()));
}

void Runner::applyMotion()
{
    if (!sc_.motion.active || std::isnan(clock_.t0_s)) return;
    // The forces of the coming step are evaluated at its end, as for a gravity tilt.
    const double dt = world_->timeStep(), t = world_->time() + dt;
    const MotionState s = motion_.at(t - clock_.t0_s);
    if (sc_.motion.frame == MotionFrame::inertial) {
        world_->setLockedSpin(s.roll_rate_rad_s);
        return;
    }
    world_->setGravity(gravityInTiltedHold(sc_.world.gravity_m_s2, s.roll_rad));
    world_->setFrameMotion(holdFrame(motion_, clock_.t0_s, t, dt, sc_.motion.centre_m));
}

void Runner::addNextLayer()
{
    Particles layer = layerOf(all_sites_, clock_.layers_added, fillLayers());
    const Particles& p = world_->particles();
    double top = -INFINITY, bottom = INFINITY;
    for (size_t i = 0; i < p.size(); ++i) top = std::max(top, p.pos[i].y() + p.radius[i]);
    for (size_t i = 0; i < layer.size(); ++i) bottom = std::min(bottom, layer.pos[i].y() - layer.radius[i]);
    // Pour from just above the pile: one largest diameter of free fall.
    const double shift = std::min(0.0, top + 2.0 * largestRadius(sc_.sizes) - bottom);
    for (Vec2& x : layer.pos) x.y() += shift;
    world_->addParticles(layer);
    clock_.layers_added += 1;
}

void Runner::removeSunkParticles()
{
    if (!std::isfinite(sc_.container.sink_below_m)) return;
    TakenOut sunk;
    const std::vector<uint8_t> gone = centresBeyond(world_->particles(), sc_.container.sink_below_m, false, sunk);
    if (sunk.particles == 0) return;
    // Emptied: a World holds at least one particle, and a bed of none has nothing to measure.
    if (sunk.particles == world_->particles().size())
        throw SimulationError(fmt::format("sink at t = {:.4f} s: all {} particles left are below sink_below ({:.4g} mm), after {} "
                                          "taken out before: the container has emptied and nothing is left to measure",
                                          world_->time(), sunk.particles, sc_.container.sink_below_m * 1e3, clock_.removed_particles));
    if (shift_.started()) shift_.remove(gone, world_->particles().mass);
    world_->removeParticles(gone);
    clock_.removed_particles += int64_t(sunk.particles);
}

void Runner::pourNextBatch()
{
    const Particles batch = pourBatch(sc_, clock_.pour, world_->particles(), world_->wallStates());
    if (batch.size() > 0) world_->addParticles(batch);
    if (clock_.pour.done) clock_.phase_start_s = world_->time();  // the settle after the pour starts
}

void Runner::applyTrims()
{
    while (clock_.trims_done < int32_t(trims_.size()) &&
           world_->time() >= clock_.t0_s + trims_[size_t(clock_.trims_done)].at_s - 0.5 * world_->timeStep()) {
        const double level = trims_[size_t(clock_.trims_done)].trim()->level_m;
        const TakenOut cut = trimAbove(*world_, level);
        clock_.trimmed_particles += int64_t(cut.particles);
        clock_.trimmed_mass_kg_m += cut.mass_kg_m;
        clock_.trims_done += 1;
        if (!opt_.quiet) {
            finishProgressLine();
            fmt::print(stderr, "trim at t = {:.4f} s, level {:.4g} mm: {} particles ({:.4g} kg/m) taken out\n",
                       world_->time(), level * 1e3, cut.particles, cut.mass_kg_m);
        }
    }
}

void Runner::sampleSeries()
{
    const World& w = *world_;
    std::vector<Vec2> f(w.walls().size(), Vec2::Zero());
    for (const WallContact& c : w.contacts().wall)
        if (c.touching) f[c.j] -= c.f_n * c.normal + c.f_t * perp(c.normal);
    std::vector<double> row = {w.time(), w.kineticEnergy(), double(w.contacts().touchingCount()),
                               double(w.particles().size()), double(int(clock_.phase))};
    for (const Vec2& v : f) row.push_back(v.x()), row.push_back(v.y());
    if (sc_.motion.active) {
        const MotionState m = motion_.at(w.time() - clock_.t0_s);  // at rest before t0 (NaN: outside)
        const Vec2 a = holdAcceleration(m);
        const CargoInHold c = cargoInHoldNow();
        for (double v : {m.roll_rad * 180 / M_PI, m.offset_m.x(), m.offset_m.y(), a.x(), a.y(), c.com_x_m, c.com_y_m,
                         c.surface_angle_deg})
            row.push_back(v);
    }
    if (sc_.shift.detect) row.insert(row.end(), {containerAngleDeg(w.time()), shift_.movedFraction()});
    if (sc_.output.energy) {
        const std::vector<double> energy = energySeriesValues(w);
        row.insert(row.end(), energy.begin(), energy.end());
    }
    series_.addRow(row);
    sampleHistory();
    clock_.next_series_s += sc_.output.series_every_s;
}

void Runner::progress(bool force)
{
    if (opt_.quiet) return;
    const double now = wallClock();
    const bool tty = isTerminal();
    if (!force && now - last_progress_wall_ < (tty ? 0.2 : double(sc_.output.progress_every_s))) return;
    last_progress_wall_ = now;
    ProgressInfo info;
    info.phase = pouring() ? "pouring" : phaseName(clock_.phase);
    info.t_s = world_->time();
    info.t_end_s = std::isnan(clock_.main_end_s) ? NAN : clock_.main_end_s + sc_.sensors.window_s;
    const double elapsed = now - session_start_wall_;
    info.steps_per_s = elapsed > 0 ? double(clock_.steps_run - session_start_steps_) / elapsed : 0;
    info.dt_s = world_->timeStep();
    info.kinetic_energy_j_m = world_->kineticEnergy();
    info.particles = world_->particles().size();
    printProgress(info, tty);
}

const char* phaseName(Phase p)
{
    switch (p) {
    case Phase::fill: return "settling";
    case Phase::main: return "events";
    case Phase::final_settle: return "final settle";
    case Phase::measure: return "measuring";
    case Phase::done: return "done";
    }
    return "?";
}

} // namespace oh
