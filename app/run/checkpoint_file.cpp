#include "run/checkpoint_file.h"

#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "errors.h"

namespace oh {
namespace {

constexpr char kMagic[16] = "orehold-ckpt";
constexpr char kOldMagicPrefix[] = "orehold-ckpt-"; // formats 1 and 2 had the version in the magic

struct Header {
    char magic[16];
    uint32_t format;
    uint32_t reserved;
    uint64_t layout;
    uint64_t scenario_hash;
    uint64_t payload_bytes;
    uint64_t checksum;
};
static_assert(sizeof(Header) == kCheckpointHeaderBytes);

} // namespace

uint64_t fnv1a64(std::string_view bytes)
{
    uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::string sealCheckpoint(const std::string& payload, const CheckpointStamp& stamp)
{
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.format = kCheckpointFormat;
    h.layout = stamp.layout;
    h.scenario_hash = stamp.scenario_hash;
    h.payload_bytes = payload.size();
    h.checksum = fnv1a64(payload);
    std::string out(reinterpret_cast<const char*>(&h), sizeof h);
    return out + payload;
}

std::string openCheckpoint(const std::string& file, const CheckpointStamp& expect, const std::string& source)
{
    const auto refuse = [&](const std::string& why) {
        return InputError(fmt::format("{}: {}; not loaded (start the run again with `orehold run`)", source, why));
    };
    if (file.compare(0, sizeof kOldMagicPrefix - 1, kOldMagicPrefix) == 0)
        throw refuse(fmt::format("checkpoint of an older format, this build reads format {}", kCheckpointFormat));
    Header h{};
    if (file.size() < sizeof h) {
        if (file.compare(0, std::min(file.size(), sizeof kMagic), kMagic, std::min(file.size(), sizeof kMagic)) == 0)
            throw refuse(fmt::format("truncated checkpoint ({} bytes, shorter than its {}-byte header)", file.size(), sizeof h));
        throw refuse("not an orehold checkpoint");
    }
    std::memcpy(&h, file.data(), sizeof h);
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) throw refuse("not an orehold checkpoint");
    if (h.format != kCheckpointFormat)
        throw refuse(fmt::format("checkpoint format {}, this build reads format {}", h.format, kCheckpointFormat));
    if (h.layout != expect.layout) throw refuse("checkpoint written by a build with another data layout");
    if (expect.scenario_hash != 0 && h.scenario_hash != expect.scenario_hash)
        throw refuse(fmt::format("checkpoint of another scenario (hash {:016x}; the scenario.toml beside it hashes to "
                                 "{:016x}: was it edited?)", h.scenario_hash, expect.scenario_hash));
    const uint64_t have = file.size() - sizeof h;
    if (have != h.payload_bytes)
        throw refuse(fmt::format("{} checkpoint ({} bytes of data, the header says {})",
                                 have < h.payload_bytes ? "truncated" : "overlong", have, h.payload_bytes));
    std::string payload = file.substr(sizeof h);
    if (fnv1a64(payload) != h.checksum) throw refuse("corrupt checkpoint (checksum mismatch)");
    return payload;
}

std::string openCheckpointFile(const std::string& path, const CheckpointStamp& expect, const std::string& missing)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(missing);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return openCheckpoint(bytes.str(), expect, path);
}

} // namespace oh
