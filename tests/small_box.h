#pragma once
// The tutorial's small box, the scenario the run tests use, and reading a run's files back.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

inline const std::string kSmallBox = std::string(OREHOLD_SOURCE_DIR) + "/scenarios/tutorial/small_box.toml";

inline std::string slurp(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
