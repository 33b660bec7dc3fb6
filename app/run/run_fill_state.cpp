// The runner's side of fill_state.bin (run/fill_state.h): the header of checkpoint.bin (format,
// layout, checksum), then the fill's stamp, the clock, the World, the series so far and the
// surface the fill left. Written whole or not at all, like a checkpoint.
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/fill_state.h"
#include "run/payload_io.h"
#include "run/runner.h"
#include "world_state.h"

namespace oh {
namespace {

std::string joined(const std::vector<std::string>& columns) { return fmt::format("{}", fmt::join(columns, ",")); }

} // namespace

CheckpointStamp fillStateStamp(const ScenarioDef& sc) { return {checkpointLayout(), fnv1a64(fillStamp(sc).dump())}; }

void Runner::writeFillState() const
{
    std::ostringstream out;
    putString(out, fillStamp(sc_).dump());
    putRaw(out, clock_);
    writeWorldState(out, *world_);
    putString(out, joined(series_.columns()));
    putString(out, series_.rows());
    putRaw(out, uint64_t(series_.rowCount()));
    putProfile(out, fill_profile_);
    writeFileAtomically((std::filesystem::path(opt_.out_dir) / kFillStateFile).string(),
                        sealCheckpoint(out.str(), fillStateStamp(sc_)));
}

void Runner::startFromFill()
{
    const std::string& path = sc_.procedure.start_from;
    // The scenario is compared key by key below, so that a mismatch is named.
    const std::string payload = openCheckpointFile(path, {checkpointLayout(), 0},
                                                   fmt::format("{}: procedure.start_from: cannot read {}", sc_.file, path));
    PayloadReader r{std::istringstream(payload), path, payload.size()};
    const nlohmann::json fill = nlohmann::json::parse(r.getString(), nullptr, false);
    if (fill.is_discarded()) throw InputError(fmt::format("{}: not a fill state (its record of the scenario is not JSON)", path));
    const std::string diff = differences(fill, fillStamp(sc_));
    if (!diff.empty()) {
        std::vector<std::string> free;
        for (const char* const* k = kAfterFillKeys; *k; ++k) free.push_back(std::string(*k + 1));
        for (std::string& k : free) std::replace(k.begin(), k.end(), '/', '.');
        throw InputError(fmt::format("{}: procedure.start_from: {} holds the fill of another scenario ({}); only the keys "
                                     "that act after the fill may differ (named as in summary.json's scenario): {}", sc_.file, path, diff, fmt::join(free, ", ")));
    }
    clock_ = r.get<RunClock>();
    if (clock_.phase != Phase::fill || std::isnan(clock_.t0_s)) throw InputError(fmt::format("{}: not a fill state", path));
    checkClock(path, peekStateTime(r.in, path));
    readWorldState(r.in, *world_, path);
    const std::string columns = r.getString();
    std::string rows = r.getString();
    const uint64_t count = r.get<uint64_t>();
    // The fill's rows when this run's series has the same columns; else the series begins after the fill.
    if (columns == joined(series_.columns())) series_.restoreRows(std::move(rows), count, path + ": series");
    fill_profile_ = getProfile(r);
    if (r.left() != 0) throw InputError(fmt::format("{}: fill state has bytes left over", path));
    // This run's own cost from here on; the fill's is in the summary of the run that made it.
    clock_.wall_seconds = clock_.cpu_seconds = clock_.particle_steps = 0;
    clock_.steps_run = 0;
    clock_.frames = 0;
    clock_.forecast = opt_.forecast;
    beginMain(clock_.t0_s);
    outputsDue(clock_.t0_s);  // what the filling run wrote in the step its fill ended
}

} // namespace oh
