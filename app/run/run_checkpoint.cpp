// Checkpoints: the World's state, the runner's clock, the sensor sums and the series so far, in
// one file written whole (temporary name, then rename), sealed with a header (checkpoint_file.h)
// that makes `resume` refuse a truncated or corrupt file, another format or another scenario.
#include <filesystem>
#include <fmt/format.h>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/payload_io.h"
#include "run/runner.h"
#include "world_state.h"

namespace oh {
namespace {

std::string checkpointPath(const std::string& dir) { return (std::filesystem::path(dir) / "checkpoint.bin").string(); }

} // namespace

uint64_t checkpointLayout()
{
    return fnv1a64(fmt::format("RunClock {} SettleRecord {} Contact {} WallContact {} PolygonShape {} Vec2 {} ShiftDetector {} EnergyBalance {}",
                               sizeof(RunClock), sizeof(SettleRecord), sizeof(Contact), sizeof(WallContact), sizeof(PolygonShape), sizeof(Vec2),
                               ShiftDetector::stateBytes(), sizeof(EnergyBalance)));
}

CheckpointStamp checkpointStamp(const ScenarioDef& sc)
{
    // Not the file's path: the run folder's scenario.toml is read by whatever path the user gives
    // `resume` (relative, absolute, the folder moved), and it names the same scenario.
    nlohmann::json scenario = scenarioJson(sc);
    scenario.erase("file");
    return {checkpointLayout(), fnv1a64(scenario.dump())};
}

void Runner::writeCheckpoint() const
{
    std::ostringstream out;
    putRaw(out, clock_);
    putRecords(out, settle_records_);
    writeWorldState(out, *world_);
    sensors_->save(out);
    putString(out, series_.rows());
    putRaw(out, uint64_t(series_.rowCount()));
    putRaw(out, uint64_t(frame_files_.size()));
    for (const auto& [t, name] : frame_files_) {
        putRaw(out, t);
        putString(out, name);
    }
    putProfile(out, fill_profile_);
    shift_.save(out);
    if (history_) history_->save(out);
    writeFileAtomically(checkpointPath(opt_.out_dir), sealCheckpoint(out.str(), checkpointStamp(sc_)));
}

void Runner::readCheckpoint()
{
    const std::string path = checkpointPath(opt_.out_dir);
    const std::string payload = openCheckpointFile(path, checkpointStamp(sc_), fmt::format("{}: no checkpoint to resume from", path));
    PayloadReader r{std::istringstream(payload), path, payload.size()};
    clock_ = r.get<RunClock>();
    if (int32_t(clock_.phase) < 0 || clock_.phase > Phase::done) throw InputError(fmt::format("{}: bad run phase", path));
    settle_records_ = r.getRecords<SettleRecord>();
    checkClock(path, peekStateTime(r.in, path));
    // Events first: walls removed or tilted by then must be so before the contacts are restored.
    if (!std::isnan(clock_.t0_s)) applyEvents(clock_.t0_s);
    readWorldState(r.in, *world_, path);
    sensors_->load(r.in, path);
    std::string rows = r.getString();
    series_.restoreRows(std::move(rows), r.get<uint64_t>(), path + ": series");
    const uint64_t frames = r.get<uint64_t>();
    if (frames > payload.size()) throw r.truncated();
    for (uint64_t k = 0; k < frames; ++k) {
        const double t = r.get<double>();
        frame_files_.emplace_back(t, r.getString());
    }
    fill_profile_ = getProfile(r);
    shift_.load(r.in, path, payload.size() - size_t(r.in.tellg()), world_->particles().size());
    if (history_) history_->load(r.in, path, payload.size() - size_t(r.in.tellg()));
    if (uint64_t(r.in.tellg()) != payload.size()) throw InputError(fmt::format("{}: checkpoint has bytes left over", path));
}

} // namespace oh
