// The run clock as read back from checkpoint.bin or fill_state.bin. Both files are sealed by a
// checksum, but a payload sealed by a fuzzer or written by a faulty build reaches the reader
// whole: its counters index the runner's lists and its times are waited for, so one out of
// range would read past a list or keep the run waiting for a time that never comes.
#include <cfloat>
#include <cmath>
#include <fmt/format.h>

#include "errors.h"
#include "packing.h"
#include "run/runner.h"

namespace oh {

void Runner::checkClock(const std::string& path, double t) const
{
    const double dt = world_->timeStep();
    const auto refuse = [&](const char* key, double v, double lo, double hi) {
        if (v >= lo && v <= hi) return;  // false for NaN
        throw InputError(fmt::format("{}: run clock: {} = {} out of range (allowed: {:.17g} to {:.17g})", path, key, v, lo, hi));
    };
    // A time the run waits for comes within its interval of now (and a step either way).
    const auto next = [&](const char* key, double v, double every_s) {
        if (every_s > 0) refuse(key, v, t - every_s - dt, t + every_s + dt);
        else refuse(key, v, -DBL_MAX, DBL_MAX);  // never waited for: any number
    };
    refuse("layers_added", clock_.layers_added, 1, sc_.fill.method == FillMethod::layers ? std::max(fillLayers(), 1) : 1);
    refuse("trims_done", clock_.trims_done, 0, double(trims_.size()));
    refuse("frames", clock_.frames, 0, INT32_MAX - 1);
    refuse("phase_start_s", clock_.phase_start_s, 0, t + dt);
    // Once the fill has ended, the events are timed from t0 (resume recomputes their end from it).
    if (clock_.phase != Phase::fill || !std::isnan(clock_.t0_s)) refuse("t0_s", clock_.t0_s, 0, t + dt);
    next("next_check_s", clock_.next_check_s, sc_.procedure.settle_check_s);
    next("next_series_s", clock_.next_series_s, sc_.output.series_every_s);
    next("next_frame_s", clock_.next_frame_s, sc_.output.frame_every_s);
    next("next_checkpoint_s", clock_.next_checkpoint_s, sc_.output.checkpoint_every_s);
    if (pouring()) {
        refuse("pour.start_s", clock_.pour.start_s, 0, t + dt);
        next("pour.next_batch_s", clock_.pour.next_batch_s,
             pourBatchInterval(sc_.pour, sc_.world.gravity_m_s2.norm(), largestRadius(sc_.sizes)));
        refuse("pour.idle_batches", clock_.pour.idle_batches, 0, kBlockedBatches - 1);
        // NaN poured so far: no particle ever falls due, and the pour never ends.
        refuse("pour.mass_kg_m", clock_.pour.mass_kg_m, 0, DBL_MAX);
    }
    refuse("pour.done", clock_.pour.done, 0, 2);
}

} // namespace oh
