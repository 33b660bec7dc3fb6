// Checkpoints: the World's state, the runner's clock, the sensor sums and the series so far, in
// one file written whole (temporary name, then rename).
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "errors.h"
#include "run/runner.h"
#include "world_state.h"

namespace oh {
namespace {

constexpr char kMagic[16] = "orehold-ckpt-2";

std::string checkpointPath(const std::string& dir) { return (std::filesystem::path(dir) / "checkpoint.bin").string(); }

void putString(std::ostream& out, const std::string& s)
{
    const uint64_t n = s.size();
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(s.data(), std::streamsize(n));
}

std::string getString(std::istream& in, const std::string& source)
{
    uint64_t n = 0;
    if (!in.read(reinterpret_cast<char*>(&n), sizeof n) || n > (uint64_t(1) << 34))
        throw InputError(fmt::format("{}: truncated checkpoint", source));
    std::string s(n, '\0');
    if (!in.read(s.data(), std::streamsize(n))) throw InputError(fmt::format("{}: truncated checkpoint", source));
    return s;
}

} // namespace

void Runner::writeCheckpoint() const
{
    writeFileAtomically(checkpointPath(opt_.out_dir), [&](std::ostream& out) {
        out.write(kMagic, sizeof kMagic);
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
    });
}

void Runner::readCheckpoint()
{
    const std::string path = checkpointPath(opt_.out_dir);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: no checkpoint to resume from", path));
    char magic[sizeof kMagic];
    if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
        throw InputError(fmt::format("{}: not an orehold checkpoint (or another version)", path));
    if (!in.read(reinterpret_cast<char*>(&clock_), sizeof clock_)) throw InputError(fmt::format("{}: truncated checkpoint", path));
    // Events first: walls removed or tilted by then must be so before the contacts are restored.
    if (!std::isnan(clock_.t0_s)) applyEvents(clock_.t0_s);
    readWorldState(in, *world_, path);
    sensors_->load(in, path);
    std::string rows = getString(in, path);
    uint64_t count = 0, frames = 0;
    in.read(reinterpret_cast<char*>(&count), sizeof count);
    series_.restoreRows(std::move(rows), count);
    in.read(reinterpret_cast<char*>(&frames), sizeof frames);
    if (!in || frames > 10'000'000) throw InputError(fmt::format("{}: truncated checkpoint", path));
    for (uint64_t k = 0; k < frames; ++k) {
        double t = 0;
        in.read(reinterpret_cast<char*>(&t), sizeof t);
        frame_files_.emplace_back(t, getString(in, path));
    }
    if (!in) throw InputError(fmt::format("{}: truncated checkpoint", path));
}

} // namespace oh
