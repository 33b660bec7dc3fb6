#pragma once
// Carries out a scenario's procedure on a World: fill (at once, in layers, each settled, or
// poured from a spout), events (remove a wall, tilt by walls or by gravity, trim), an optional final settle, and a measuring
// window in which the wall sensors average; with a ship motion, the pressure histories. Writes the run folder (run_outputs.cpp) and
// checkpoints (run_checkpoint.cpp), from which `orehold resume` continues bit for bit.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "csv_writer.h"
#include "motion/ship_motion.h"
#include "run/cargo_shape.h"
#include "run/checkpoint_file.h"
#include "run/pour.h"
#include "run/pressure_history.h"
#include "run/settle_record.h"
#include "run/shift_detector.h"
#include "run/tilt_schedule.h"
#include "scenario/scenario.h"
#include "wall_sensors.h"
#include "world.h"

namespace oh {

enum class Phase : int32_t { fill = 0, main = 1, final_settle = 2, measure = 3, done = 4 };

/// run/forecast.h's Forecast of the fresh run, wall-clock seconds: its wall_s and wall_longest_s.
struct RunForecast {
    double wall_s = NAN;
    double longest_s = NAN;
};

/// Everything besides the World that a checkpoint must carry. Plain data, saved as is.
struct RunClock {
    Phase phase = Phase::fill;
    int32_t layers_added = 1;
    double phase_start_s = 0;       ///< start of the current settle or measure phase
    double t0_s = NAN;              ///< end of filling: events are timed from here
    double main_end_s = NAN;
    double next_check_s = 0, next_series_s = 0, next_frame_s = 0, next_checkpoint_s = 0;
    int32_t frames = 0;
    int32_t unused = 0;             ///< padding, written as zero: the clock is saved as raw bytes
    int64_t removed_particles = 0;  ///< taken out by the sink
    double wall_seconds = 0;        ///< spent so far, across resumes
    double cpu_seconds = 0;         ///< the process's CPU time, likewise
    RunForecast forecast;           ///< RunOptions::forecast of the fresh run
    int64_t steps_run = 0;
    double particle_steps = 0;      ///< sum over steps of the particles then in the world
    PourState pour;                 ///< fill = pour
    CargoShape after_fill;          ///< the cargo when the fill has settled
    int32_t trims_done = 0;         ///< trim events applied (in the order of their times)
    int32_t unused_too = 0;         ///< padding, likewise
    int64_t trimmed_particles = 0;
    double trimmed_mass_kg_m = 0;
    double roll_extreme_rad[2] = {0, 0};  ///< the largest roll pictured so far, port and starboard side down
};
static_assert(sizeof(RunClock) == 296, "RunClock has padding");

struct RunOptions {
    std::string out_dir;
    const std::atomic<bool>* stop = nullptr; ///< set by SIGINT/SIGTERM
    double stop_at_s = INFINITY;             ///< act as if stopped at this simulated time (tests)
    bool quiet = false;
    int threads = 0;                         ///< WorldDef::threads: 0 all cores; never changes the results
    RunForecast forecast;                    ///< kept in summary.json beside the actual time
};

class Runner {
public:
    /// A fresh run of `scenario` (already loaded) into opt.out_dir.
    Runner(ScenarioDef scenario, RunOptions opt);
    /// Continues the run in opt.out_dir from its checkpoint (scenario as saved in that folder).
    static Runner resume(ScenarioDef scenario, RunOptions opt);

    /// Runs to the end or to a stop; returns the process exit code (0; kExpectationFailedExit when
    /// an [[expect]] of the scenario failed; 130 when stopped).
    int run();

private:
    Runner(ScenarioDef scenario, RunOptions opt, bool fresh);
    void stepOnce();
    void phaseLogic();
    /// The fill has settled at t: the events from t, the pressure history, the main phase.
    void beginMain(double t);
    /// The frame and the checkpoint a step at time t is due to write.
    void outputsDue(double t);
    bool settledNow() const;
    bool settlePhaseOver();
    void applyEvents(double t0);
    void startMeasure();
    void addNextLayer();
    bool pouring() const { return sc_.fill.method == FillMethod::pour && !clock_.pour.done; }
    /// The layers a layered fill comes in: fill.layers, or one per site where there are fewer.
    int fillLayers() const { return std::min<int>(sc_.fill.layers, int(all_sites_.size())); }
    void pourNextBatch();
    void applyTrims();
    /// The cargo now, and its surface profile across the container's extent.
    CargoShape cargoNow(SurfaceProfile& profile) const;
    /// The surface profile's bin: output.surface_bin, or two largest diameters.
    double surfaceBinM() const;
    void applyGravityTilt();
    /// Tilt by walls: a disc the paper's cap locks turns with the walls (World::setLockedSpin),
    /// as it does at rest in a tilt by gravity, where the container does not turn.
    void applyWallTilt();
    /// The motion for the next step. Hold frame: gravity turned by -roll and the frame's
    /// fictitious forces; inertial frame: the spin of locked discs (the walls move by themselves).
    void applyMotion();
    void removeSunkParticles();
    void sampleSeries();
    /// The shift detector (run_shift.cpp): its reference at the tilt's start, then a sample when due.
    void sampleShift();
    ContainerPose containerPose(double t) const;
    /// The container's angle to gravity: tilts by walls and by gravity together, deg.
    double containerAngleDeg(double t) const;
    /// results.shift_* for summary.json; prints the onset.
    nlohmann::json shiftResults() const;
    /// The pressure history's interval closed at a series sample, and the picture when the roll is
    /// at an extreme (run_history.cpp).
    void sampleHistory();
    /// The cargo's centre of mass and surface angle in the hold's axes, now.
    CargoInHold cargoInHoldNow() const;
    HistoryWindow historyWindow() const;
    /// Each wall's `history`, results.pressure_history, and bins.csv.
    void historyResults(nlohmann::json& walls, nlohmann::json& results) const;
    void writeFrame();
    void writePage() const;
    void writeCheckpoint() const;
    void readCheckpoint();
    /// Refuses a clock read back (checkpoint.bin, fill_state.bin) whose counters or awaited times
    /// are out of range for this run at its state's time t_s (run_clock_check.cpp).
    void checkClock(const std::string& path, double t_s) const;
    /// fill_state.bin in the run folder (run/fill_state.h), at the end of the fill.
    void writeFillState() const;
    /// Instead of filling: the state procedure.start_from names, then beginMain at its t0.
    void startFromFill();
    /// Writes the run's files; returns the scenario's expectations checked against the results.
    std::vector<ExpectOutcome> writeResults() const;
    void progress(bool force);

    ScenarioDef sc_;
    RunOptions opt_;
    Particles all_sites_;               ///< every particle at its lattice place (layers come from here)
    std::unique_ptr<World> world_;
    std::vector<SettleRecord> settle_records_;  ///< the settle phases ended so far, in order
    std::unique_ptr<WallSensors> sensors_;
    CsvTable series_;
    std::vector<std::pair<double, std::string>> frame_files_;
    RunClock clock_;
    TiltSchedule gravity_tilt_;         ///< from the tilt events with method = gravity, once t0 is known
    TiltSchedule wall_tilt_;            ///< ... with method = walls
    std::vector<EventDef> trims_;       ///< the trim events, by time
    SurfaceProfile fill_profile_;       ///< the surface when the fill had settled (checkpointed)
    ShipMotion motion_;                 ///< [motion], from t0 (none before applyEvents)
    ShiftDetector shift_;
    std::unique_ptr<PressureHistory> history_;  ///< with a [motion]
    double last_progress_wall_ = -1e9;
    double session_start_wall_ = 0;
    int64_t session_start_steps_ = 0;
};

const char* phaseName(Phase p);

/// What checkpoints of `sc` are sealed with: the layout of the structs saved as raw bytes, and
/// the hash of the scenario as run (every default filled in).
CheckpointStamp checkpointStamp(const ScenarioDef& sc);
/// The layout part of it (fill_state.bin's header carries it too).
uint64_t checkpointLayout();
/// What fill_state.bin of `sc`'s fill is sealed with: the layout, and the hash of the fill's
/// record of the scenario (fillStamp), which the file also carries whole.
CheckpointStamp fillStateStamp(const ScenarioDef& sc);

/// The layer of all_sites that comes in as number k of n (k = 0 first).
Particles layerOf(const Particles& all_sites, int k, int n);

} // namespace oh
