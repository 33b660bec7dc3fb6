#pragma once
// A line "Key:   N kB" of /proc/self/status (Linux), in bytes: VmRSS (resident now), VmHWM (its
// peak). VmHWM, not getrusage's ru_maxrss, where the peak must be this process's own: ru_maxrss
// keeps the parent's peak across exec (a bench started by python would report python's).
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace oh {

inline double processStatusBytes(const char* key)
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(key, 0) == 0) return 1024.0 * std::stod(line.substr(std::strlen(key)));
    throw std::runtime_error(std::string("/proc/self/status has no ") + key);
}

} // namespace oh
