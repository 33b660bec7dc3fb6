#pragma once
// The runs whose checkpoints fuzz_checkpoint reads, each with parts of the run clock and payload
// the others lack: a lattice fill, a layered fill, a pour with a trim, a ship motion with its
// pressure history and the shift detector; fuzz_fill_state reads their fill states. An input's
// first byte picks one (bits 1 and 2) and says whether the rest is sealed as a valid payload for
// it (bit 0), so that the reader behind the checksum is fuzzed too. The fuzz targets seed their
// corpora from these runs, and tests/test_checkpoint.cpp replays the findings by the same rule.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "errors.h"
#include "run/checkpoint_file.h"
#include "scenario/scenario.h"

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

/// The bytes of the file an input stands for: the rest after its first byte, sealed with
/// `stamp` where the first byte says so.
inline std::string fuzzInputFile(const std::string& input, const CheckpointStamp& stamp)
{
    const std::string rest = input.substr(1);
    return fuzzInputSealed(uint8_t(input[0])) ? sealCheckpoint(rest, stamp) : rest;
}

/// A fuzz target's step: the file that input `data` stands for written to `file`, for the case
/// its first byte picks (stamp_of(k): what that case's files are sealed with), then read by
/// load(k). An InputError is the reader's expected answer to a bad file.
template <class StampOf, class Load>
int fuzzReadInput(const uint8_t* data, size_t size, const std::filesystem::path& file, StampOf stamp_of, Load load)
{
    if (size == 0) return 0;
    const size_t k = fuzzCheckpointIndex(data[0]);
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        << fuzzInputFile(std::string(reinterpret_cast<const char*>(data), size), stamp_of(k));
    try {
        load(k);
    } catch (const InputError&) {
    }
    return 0;
}

/// Each case's scenario, with `more` set after its own sets.
inline std::vector<ScenarioDef> fuzzCaseScenarios(const std::vector<std::string>& more = {})
{
    std::vector<ScenarioDef> out;
    for (const FuzzCheckpointCase& c : fuzzCheckpointCases()) {
        std::vector<std::string> sets = c.sets;
        sets.insert(sets.end(), more.begin(), more.end());
        out.push_back(loadScenario(std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + c.scenario, sets));
    }
    return out;
}

/// A fuzz target's own empty folder for the files it reads, named for it and the process.
inline std::filesystem::path fuzzFolder(const std::string& target)
{
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("orehold_fuzz_" + target + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// With OREHOLD_FUZZ_SEEDS=DIR in the environment (tools/fuzz): write_seeds(DIR) writes the
/// target's seeds, and the process ends.
template <class Write>
void fuzzSeedsIfAsked(Write write_seeds)
{
    if (const char* corpus = std::getenv("OREHOLD_FUZZ_SEEDS")) {
        std::filesystem::create_directories(corpus);
        write_seeds(std::filesystem::path(corpus));
        std::exit(0);
    }
}

/// Case k's two seeds in `corpus`, from its saved file (checkpoint.bin, fill_state.bin): the
/// file as is, and its payload to be sealed.
inline void writeFuzzSeeds(const std::filesystem::path& corpus, size_t k, const std::filesystem::path& saved)
{
    std::ostringstream bytes;
    bytes << std::ifstream(saved, std::ios::binary).rdbuf();
    const std::string file = bytes.str();
    std::ofstream(corpus / ("seed_file_" + std::to_string(k)), std::ios::binary) << char(2 * k) << file;
    std::ofstream(corpus / ("seed_payload_" + std::to_string(k)), std::ios::binary)
        << char(2 * k + 1) << file.substr(kCheckpointHeaderBytes);
}

} // namespace oh
