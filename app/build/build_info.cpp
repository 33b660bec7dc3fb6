#include "build/build_info.h"

#include <fmt/format.h>
#include <thread>
#include <vector>

#include "box2d_broadphase.h"
#include "build_version.h"  // generated at every build (tools/build_version.cmake)

namespace oh {
namespace {

std::vector<std::string>& commandLine()
{
    static std::vector<std::string> args;
    return args;
}

bool dirty() { return std::string(OREHOLD_GIT_DESCRIBE).find("-dirty") != std::string::npos; }

} // namespace

void setCommandLine(int argc, const char* const* argv) { commandLine().assign(argv, argv + argc); }

nlohmann::json buildJson()
{
    return {{"release", OREHOLD_RELEASE},
            {"git_describe", OREHOLD_GIT_DESCRIBE},
            {"dirty", dirty()},
            {"compiler", OREHOLD_COMPILER},
            {"flags", OREHOLD_FLAGS},
            {"build_type", OREHOLD_BUILD_TYPE},
            {"box2d", box2dVersion()},
            {"cores", std::thread::hardware_concurrency()},
            {"command_line", commandLine()}};
}

std::string versionText()
{
    return fmt::format("orehold {} ({}{})\ncompiler: {} ({} build, flags: {})\nBox2D: {}\n", OREHOLD_RELEASE,
                       OREHOLD_GIT_DESCRIBE, dirty() ? ", with uncommitted changes" : "", OREHOLD_COMPILER,
                       OREHOLD_BUILD_TYPE, OREHOLD_FLAGS, box2dVersion());
}

} // namespace oh
