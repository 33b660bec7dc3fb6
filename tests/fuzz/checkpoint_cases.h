#pragma once
// The runs whose checkpoints fuzz_checkpoint reads, each with parts of the run clock and payload
// the others lack: a lattice fill, a layered fill, a pour with a trim, a ship motion with its
// pressure history and the shift detector; fuzz_fill_state reads their fill states. An input's
// first byte picks one (bits 1 and 2) and says whether the rest is sealed as a valid payload for
// it (bit 0), so that the reader behind the checksum is fuzzed too. The fuzz targets seed their
// corpora from these runs, and tests/test_checkpoint.cpp replays the findings by the same rule.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run/checkpoint_file.h"

namespace oh {

struct FuzzCheckpointCase {
    const char* scenario;  ///< under scenarios/
    std::vector<std::string> sets;
    double stop_s;         ///< where the seed's run stops and checkpoints
};

inline const std::vector<FuzzCheckpointCase>& fuzzCheckpointCases()
{
    static const std::vector<FuzzCheckpointCase> cases = {
        {"tutorial/small_box.toml", {}, 0.02},
        {"tutorial/small_box.toml", {"particles.fill=\"layers\"", "particles.layers=2", "expect=[]"}, 0.02},
        {"hold/pour_and_trim.toml", {}, 0.05},
        {"motion/design_roll.toml", {"shift.detect=true", "expect=[]"}, 0.4},  // past the fill: the motion has begun
    };
    return cases;
}

inline size_t fuzzCheckpointIndex(uint8_t first_byte) { return (first_byte >> 1) & 3; }
inline const FuzzCheckpointCase& fuzzCheckpointCase(uint8_t first_byte) { return fuzzCheckpointCases()[fuzzCheckpointIndex(first_byte)]; }
inline bool fuzzInputSealed(uint8_t first_byte) { return (first_byte & 1) != 0; }

/// Case k's two seeds in `corpus`, from the bytes of its file (checkpoint.bin, fill_state.bin):
/// the file as is, and its payload to be sealed.
inline void writeFuzzSeeds(const std::filesystem::path& corpus, size_t k, const std::string& file)
{
    std::ofstream(corpus / ("seed_file_" + std::to_string(k)), std::ios::binary) << char(2 * k) << file;
    std::ofstream(corpus / ("seed_payload_" + std::to_string(k)), std::ios::binary)
        << char(2 * k + 1) << file.substr(kCheckpointHeaderBytes);
}

} // namespace oh
