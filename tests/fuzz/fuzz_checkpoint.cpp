// libFuzzer target: the bytes of checkpoint.bin in, a resumable Runner or an InputError out.
// The first byte picks the run and whether the rest is sealed (checkpoint_cases.h); an unsealed
// rest is the file as is (the header's checks). With OREHOLD_FUZZ_SEEDS=DIR in the environment it
// writes the seeds instead (each case's checkpoint, as a file and as a payload to seal) and exits.
#include <cstdint>
#include <filesystem>

#include "checkpoint_cases.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static std::vector<oh::ScenarioDef>* g_scenarios;
static oh::RunOptions* g_options;

static void writeSeeds(const fs::path& corpus)
{
    for (size_t k = 0; k < g_scenarios->size(); ++k) {
        oh::RunOptions opt = *g_options;
        opt.out_dir += "_seed";
        fs::remove_all(opt.out_dir);
        opt.stop_at_s = oh::fuzzCheckpointCases()[k].stop_s;
        oh::Runner((*g_scenarios)[k], opt).run();
        oh::writeFuzzSeeds(corpus, k, fs::path(opt.out_dir) / "checkpoint.bin");
        fs::remove_all(opt.out_dir);
    }
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    g_scenarios = new std::vector<oh::ScenarioDef>(oh::fuzzCaseScenarios());
    g_options = new oh::RunOptions;
    g_options->out_dir = oh::fuzzFolder("checkpoint").string();
    g_options->quiet = true;
    oh::fuzzSeedsIfAsked(writeSeeds);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return oh::fuzzReadInput(
        data, size, fs::path(g_options->out_dir) / "checkpoint.bin",
        [](size_t k) { return oh::checkpointStamp((*g_scenarios)[k]); },
        [](size_t k) { oh::Runner::resume((*g_scenarios)[k], *g_options); });
}
