// libFuzzer target: the bytes of checkpoint.bin in, a resumable Runner or an InputError out.
// An even first byte: the rest is the file as is (the header's checks). An odd one: the rest is
// sealed as a valid payload for the scenario, so that the payload reader behind the checksum is
// fuzzed too.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static oh::ScenarioDef* g_scenario;
static oh::RunOptions* g_options;

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    const fs::path dir = fs::temp_directory_path() / ("orehold_fuzz_checkpoint_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    g_scenario = new oh::ScenarioDef(oh::loadScenario(std::string(OREHOLD_SOURCE_DIR) + "/scenarios/tutorial/small_box.toml", {}));
    g_options = new oh::RunOptions;
    g_options->out_dir = dir.string();
    g_options->quiet = true;
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0) return 0;
    std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    if (data[0] & 1) bytes = oh::sealCheckpoint(bytes, oh::checkpointStamp(*g_scenario));
    std::ofstream(fs::path(g_options->out_dir) / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    try {
        oh::Runner::resume(*g_scenario, *g_options);
    } catch (const oh::InputError&) {
    }
    return 0;
}
