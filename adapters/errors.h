#pragma once
// Three kinds of failure: bad input (the user's to fix; exit code 2), a run that went wrong
// (blow-up, NaN; exit code 3) and an output file that could not be written (full disk, no
// permission; exit code 4). Each carries a message meant to be printed as is.
#include <stdexcept>
#include <string>

namespace oh {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct OutputError : std::runtime_error { using std::runtime_error::runtime_error; };

} // namespace oh
