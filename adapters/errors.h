#pragma once
// Two kinds of failure: bad input (the user's to fix; exit code 2) and a run that went wrong
// (blow-up, NaN; exit code 3). Both carry a message meant to be printed as is.
#include <stdexcept>
#include <string>

namespace oh {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace oh
