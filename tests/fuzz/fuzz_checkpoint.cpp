// libFuzzer target: the bytes of checkpoint.bin in, a resumable Runner or an InputError out.
// The first byte picks the run and whether the rest is sealed (checkpoint_cases.h); an unsealed
// rest is the file as is (the header's checks). With OREHOLD_FUZZ_SEEDS=DIR in the environment it
// writes the seeds instead (each case's checkpoint, as a file and as a payload to seal) and exits.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "checkpoint_cases.h"
#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static std::vector<oh::ScenarioDef>* g_scenarios;
static oh::RunOptions* g_options;

static void writeSeeds(const fs::path& corpus)
{
    fs::create_directories(corpus);
    for (size_t k = 0; k < g_scenarios->size(); ++k) {
        oh::RunOptions opt = *g_options;
        opt.out_dir += "_seed";
        fs::remove_all(opt.out_dir);
        opt.stop_at_s = oh::fuzzCheckpointCases()[k].stop_s;
        oh::Runner((*g_scenarios)[k], opt).run();
        std::ostringstream file;
        file << std::ifstream(fs::path(opt.out_dir) / "checkpoint.bin", std::ios::binary).rdbuf();
        oh::writeFuzzSeeds(corpus, k, file.str());
        fs::remove_all(opt.out_dir);
    }
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    const fs::path dir = fs::temp_directory_path() / ("orehold_fuzz_checkpoint_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    g_scenarios = new std::vector<oh::ScenarioDef>;
    for (const oh::FuzzCheckpointCase& c : oh::fuzzCheckpointCases())
        g_scenarios->push_back(oh::loadScenario(std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + c.scenario, c.sets));
    g_options = new oh::RunOptions;
    g_options->out_dir = dir.string();
    g_options->quiet = true;
    if (const char* seeds = std::getenv("OREHOLD_FUZZ_SEEDS")) {
        writeSeeds(seeds);
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0) return 0;
    const oh::ScenarioDef& sc = (*g_scenarios)[oh::fuzzCheckpointIndex(data[0])];
    std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    if (oh::fuzzInputSealed(data[0])) bytes = oh::sealCheckpoint(bytes, oh::checkpointStamp(sc));
    std::ofstream(fs::path(g_options->out_dir) / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    try {
        oh::Runner::resume(sc, *g_options);
    } catch (const oh::InputError&) {
    }
    return 0;
}
