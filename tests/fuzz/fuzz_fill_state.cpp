// libFuzzer target: the bytes of fill_state.bin in, a Runner begun from them
// (procedure.start_from) or an InputError out. The same runs as fuzz_checkpoint's, picked by the
// first byte by the same rule (checkpoint_cases.h); a sealed rest is sealed as the fill state of
// that run's scenario, so the reader behind the checksum (the scenario's record, the clock, the
// World, the series, the surface) is fuzzed too. With OREHOLD_FUZZ_SEEDS=DIR in the environment
// it writes the seeds instead (each run's fill state, as a file and as a payload to seal) and exits.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "checkpoint_cases.h"
#include "errors.h"
#include "run/fill_state.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static fs::path* g_dir;                         // the fill's folder: the input goes to its fill_state.bin
static std::vector<oh::ScenarioDef>* g_starts;  // each case's scenario begun from g_dir
static oh::RunOptions* g_options;

static void writeSeeds(const fs::path& corpus)
{
    const std::vector<oh::ScenarioDef> fills = oh::fuzzCaseScenarios({"output.fill_state=true"});
    for (size_t k = 0; k < fills.size(); ++k) {
        oh::RunOptions opt = *g_options;
        opt.out_dir = (*g_dir / "seed").string();
        fs::remove_all(opt.out_dir);
        // A tenth of a second at a time until the fill is saved: the rest of the run is not needed.
        const fs::path saved = fs::path(opt.out_dir) / oh::kFillStateFile;
        bool ended = false;
        for (opt.stop_at_s = 0.1; !ended && !fs::exists(saved); opt.stop_at_s += 0.1)
            ended = (opt.stop_at_s < 0.15 ? oh::Runner(fills[k], opt) : oh::Runner::resume(fills[k], opt)).run() !=
                    oh::exit_interrupted;
        if (!fs::exists(saved)) std::abort();  // the run ended without saving its fill: no seed
        oh::writeFuzzSeeds(corpus, k, saved);
        fs::remove_all(opt.out_dir);
    }
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    g_dir = new fs::path(oh::fuzzFolder("fill_state"));
    std::ofstream(*g_dir / oh::kFillStateFile);  // the scenario reader wants start_from to exist
    g_starts = new std::vector<oh::ScenarioDef>(oh::fuzzCaseScenarios({"procedure.start_from=\"" + g_dir->string() + "\""}));
    g_options = new oh::RunOptions;
    g_options->out_dir = (*g_dir / "run").string();
    g_options->quiet = true;
    oh::fuzzSeedsIfAsked(writeSeeds);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return oh::fuzzReadInput(
        data, size, *g_dir / oh::kFillStateFile, [](size_t k) { return oh::fillStateStamp((*g_starts)[k]); },
        [](size_t k) { oh::Runner((*g_starts)[k], *g_options); });  // reads the fill state; nothing is stepped
}
