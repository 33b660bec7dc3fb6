#pragma once
// What built this program, for summary.json and `orehold --version`: the source's git commit
// (`git describe --always --dirty`, taken at every build; "unknown" outside a repository), the
// project's release number, the compiler and its flags, the Box2D linked in, the machine's cores,
// and the command line of this process.
#include <string>

#include <nlohmann/json.hpp>

namespace oh {

/// Keeps this process's command line (main() calls it first).
void setCommandLine(int argc, const char* const* argv);

/// {release, git_describe, dirty, compiler, flags, build_type, box2d, cores, command_line}.
nlohmann::json buildJson();

/// The lines `orehold --version` prints: version, compiler, Box2D.
std::string versionText();

} // namespace oh
