#pragma once
// A scenario file with the given text under a fresh name in /tmp, for tests of the reader.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

inline std::string writeTempScenario(const std::string& text)
{
    char name[] = "/tmp/orehold_test_XXXXXX.toml";
    const int fd = mkstemps(name, 5);
    REQUIRE(fd >= 0);
    close(fd);
    std::ofstream(name) << text;
    return name;
}
