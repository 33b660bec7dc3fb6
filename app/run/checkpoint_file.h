#pragma once
// The envelope of checkpoint.bin, so that `resume` never loads a file it must not: a header with
// the format version, a fingerprint of the saved structs' layout (another build's format), the
// hash of the scenario it belongs to, the payload's length and its FNV-1a checksum (truncation,
// corruption). Anything that does not match is refused with an InputError (exit code 2).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace oh {

constexpr uint32_t kCheckpointFormat = 4;
/// Magic (16), format, reserved (4 each), layout, scenario hash, payload length, checksum (8 each).
constexpr size_t kCheckpointHeaderBytes = 56;

/// 64-bit FNV-1a: detects any change of a byte (not meant against tampering).
uint64_t fnv1a64(std::string_view bytes);

struct CheckpointStamp {
    uint64_t layout = 0;        ///< fingerprint of the structs saved as raw bytes
    uint64_t scenario_hash = 0; ///< fnv1a64 of the scenario as run, every default filled in (0 expected: not checked,
                                ///< the caller compares the payload's own copy, as fill_state.bin's reader does)
};

/// Header + payload, as written to checkpoint.bin.
std::string sealCheckpoint(const std::string& payload, const CheckpointStamp& stamp);

/// The payload of `file` (the bytes of a checkpoint.bin) after checking its header against `expect`.
/// Throws InputError naming `source` and what is wrong.
std::string openCheckpoint(const std::string& file, const CheckpointStamp& expect, const std::string& source);

/// openCheckpoint of the file at `path`; InputError(`missing`) when it cannot be read.
std::string openCheckpointFile(const std::string& path, const CheckpointStamp& expect, const std::string& missing);

} // namespace oh
