// libFuzzer target: TOML text in, a scenario or an InputError out; anything else (a crash, a
// sanitizer report, another exception, a hang) is a finding. The input is written as
// paper/fuzz.toml in a copy of scenarios/, so that `base = "static_box.toml"` and
// "../shapes/..." resolve as in the real files.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "errors.h"
#include "scenario/scenario.h"

namespace fs = std::filesystem;

static std::string g_input;

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    const fs::path root = fs::temp_directory_path() / ("orehold_fuzz_scenario_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    fs::copy(std::string(OREHOLD_SOURCE_DIR) + "/scenarios", root / "scenarios", fs::copy_options::recursive);
    g_input = (root / "scenarios/paper/fuzz.toml").string();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    std::ofstream(g_input, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
    try {
        oh::loadScenario(g_input, {});
    } catch (const oh::InputError&) {
    }
    return 0;
}
