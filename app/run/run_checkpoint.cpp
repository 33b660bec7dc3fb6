// Checkpoints: the World's state, the runner's clock, the sensor sums and the series so far, in
// one file written whole (temporary name, then rename), sealed with a header (checkpoint_file.h)
// that makes `resume` refuse a truncated or corrupt file, another format or another scenario.
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/runner.h"
#include "world_state.h"

namespace oh {
namespace {

std::string checkpointPath(const std::string& dir) { return (std::filesystem::path(dir) / "checkpoint.bin").string(); }

void putString(std::ostream& out, const std::string& s)
{
    const uint64_t n = s.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(s.data(), std::streamsize(n));
}

/// Reads the payload's fields; every count is checked against the bytes left.
struct PayloadReader {
    std::istringstream in;
    const std::string& source;
    size_t size;

    template <class T>
    T get()
    {
        T v{};
        if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) throw truncated();
        return v;
    }
    std::string getString()
    {
        const uint64_t n = get<uint64_t>();
        if (n > size - uint64_t(in.tellg())) throw truncated();
        std::string s(n, '\0');
        in.read(s.data(), std::streamsize(n));
        return s;
    }
    InputError truncated() const { return InputError(fmt::format("{}: checkpoint data ends early", source)); }
};

} // namespace

CheckpointStamp checkpointStamp(const ScenarioDef& sc)
{
    const std::string layout = fmt::format("RunClock {} Contact {} PolygonShape {} Vec2 {} ShiftDetector {} EnergyBalance {}",
                                           sizeof(RunClock), sizeof(Contact), sizeof(PolygonShape), sizeof(Vec2),
                                           ShiftDetector::stateBytes(), sizeof(EnergyBalance));
    // Not the file's path: the run folder's scenario.toml is read by whatever path the user gives
    // `resume` (relative, absolute, the folder moved), and it names the same scenario.
    nlohmann::json scenario = scenarioJson(sc);
    scenario.erase("file");
    return {fnv1a64(layout), fnv1a64(scenario.dump())};
}

void Runner::writeCheckpoint() const
{
    std::ostringstream out;
    out.write(reinterpret_cast<const char*>(&clock_), sizeof clock_);
    writeWorldState(out, *world_);
    sensors_->save(out);
    putString(out, series_.rows());
    const uint64_t rows = series_.rowCount();
    out.write(reinterpret_cast<const char*>(&rows), sizeof rows);
    const uint64_t frames = frame_files_.size();
    out.write(reinterpret_cast<const char*>(&frames), sizeof frames);
    for (const auto& [t, name] : frame_files_) {
        out.write(reinterpret_cast<const char*>(&t), sizeof t);
        putString(out, name);
    }
    const uint64_t bins = fill_profile_.top_m.size();
    for (double v : {fill_profile_.x0_m, fill_profile_.bin_m}) out.write(reinterpret_cast<const char*>(&v), sizeof v);
    out.write(reinterpret_cast<const char*>(&bins), sizeof bins);
    out.write(reinterpret_cast<const char*>(fill_profile_.top_m.data()), std::streamsize(bins * sizeof(double)));
    shift_.save(out);
    if (history_) history_->save(out);
    writeFileAtomically(checkpointPath(opt_.out_dir), sealCheckpoint(out.str(), checkpointStamp(sc_)));
}

void Runner::readCheckpoint()
{
    const std::string path = checkpointPath(opt_.out_dir);
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(fmt::format("{}: no checkpoint to resume from", path));
    std::ostringstream bytes;
    bytes << file.rdbuf();
    const std::string payload = openCheckpoint(bytes.str(), checkpointStamp(sc_), path);
    PayloadReader r{std::istringstream(payload), path, payload.size()};
    clock_ = r.get<RunClock>();
    if (int32_t(clock_.phase) < 0 || clock_.phase > Phase::done) throw InputError(fmt::format("{}: bad run phase", path));
    // Events first: walls removed or tilted by then must be so before the contacts are restored.
    if (!std::isnan(clock_.t0_s)) applyEvents(clock_.t0_s);
    readWorldState(r.in, *world_, path);
    sensors_->load(r.in, path);
    std::string rows = r.getString();
    series_.restoreRows(std::move(rows), r.get<uint64_t>());
    const uint64_t frames = r.get<uint64_t>();
    if (frames > payload.size()) throw r.truncated();
    for (uint64_t k = 0; k < frames; ++k) {
        const double t = r.get<double>();
        frame_files_.emplace_back(t, r.getString());
    }
    fill_profile_.x0_m = r.get<double>(), fill_profile_.bin_m = r.get<double>();
    const uint64_t bins = r.get<uint64_t>();
    if (bins > payload.size()) throw r.truncated();
    fill_profile_.top_m.resize(bins);
    for (double& v : fill_profile_.top_m) v = r.get<double>();
    shift_.load(r.in, path, payload.size() - size_t(r.in.tellg()));
    if (history_) history_->load(r.in, path, payload.size() - size_t(r.in.tellg()));
    if (uint64_t(r.in.tellg()) != payload.size()) throw InputError(fmt::format("{}: checkpoint has bytes left over", path));
}

} // namespace oh
