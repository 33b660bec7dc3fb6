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
#include <sstream>
#include <unistd.h>

#include "checkpoint_cases.h"
#include "errors.h"
#include "run/checkpoint_file.h"
#include "run/fill_state.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static fs::path* g_dir;                          // the fill's folder: the input goes to its fill_state.bin
static std::vector<oh::ScenarioDef>* g_starts;   // each case's scenario begun from g_dir
static oh::RunOptions* g_options;

static std::vector<std::string> withSet(std::vector<std::string> sets, const std::string& more)
{
    sets.push_back(more);
    return sets;
}

static std::string scenarioPath(const oh::FuzzCheckpointCase& c) { return std::string(OREHOLD_SOURCE_DIR) + "/scenarios/" + c.scenario; }

static void writeSeeds(const fs::path& corpus)
{
    fs::create_directories(corpus);
    for (size_t k = 0; k < oh::fuzzCheckpointCases().size(); ++k) {
        const oh::FuzzCheckpointCase& c = oh::fuzzCheckpointCases()[k];
        oh::RunOptions opt = *g_options;
        opt.out_dir = (*g_dir / "seed").string();
        fs::remove_all(opt.out_dir);
        // A tenth of a second at a time until the fill is saved: the rest of the run is not needed.
        const oh::ScenarioDef sc = oh::loadScenario(scenarioPath(c), withSet(c.sets, "output.fill_state=true"));
        const fs::path saved = fs::path(opt.out_dir) / oh::kFillStateFile;
        bool ended = false;
        for (opt.stop_at_s = 0.1; !ended && !fs::exists(saved); opt.stop_at_s += 0.1)
            ended = (opt.stop_at_s < 0.15 ? oh::Runner(sc, opt) : oh::Runner::resume(sc, opt)).run() != oh::exit_interrupted;
        if (!fs::exists(saved)) std::abort();  // the run ended without saving its fill: no seed
        std::ostringstream file;
        file << std::ifstream(saved, std::ios::binary).rdbuf();
        oh::writeFuzzSeeds(corpus, k, file.str());
        fs::remove_all(opt.out_dir);
    }
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    g_dir = new fs::path(fs::temp_directory_path() / ("orehold_fuzz_fill_state_" + std::to_string(::getpid())));
    fs::remove_all(*g_dir);
    fs::create_directories(*g_dir);
    std::ofstream(*g_dir / oh::kFillStateFile);  // the scenario reader wants start_from to exist
    g_options = new oh::RunOptions;
    g_options->out_dir = (*g_dir / "run").string();
    g_options->quiet = true;
    g_starts = new std::vector<oh::ScenarioDef>;
    for (const oh::FuzzCheckpointCase& c : oh::fuzzCheckpointCases())
        g_starts->push_back(oh::loadScenario(scenarioPath(c), withSet(c.sets, "procedure.start_from=\"" + g_dir->string() + "\"")));
    if (const char* seeds = std::getenv("OREHOLD_FUZZ_SEEDS")) {
        writeSeeds(seeds);
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0) return 0;
    const oh::ScenarioDef& sc = (*g_starts)[oh::fuzzCheckpointIndex(data[0])];
    std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    if (oh::fuzzInputSealed(data[0])) bytes = oh::sealCheckpoint(bytes, oh::fillStateStamp(sc));
    std::ofstream(*g_dir / oh::kFillStateFile, std::ios::binary | std::ios::trunc) << bytes;
    try {
        oh::Runner(sc, *g_options);  // reads the fill state; the run itself is not stepped
    } catch (const oh::InputError&) {
    }
    return 0;
}
