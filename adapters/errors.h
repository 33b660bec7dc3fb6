#pragma once
// Every kind of failure orehold reports, each with its own exit code (README.md, "Exit codes").
// A message is meant to be printed as is: it names the file, the key and the allowed range, or
// the particle, the step and the likely cause.
#include <stdexcept>
#include <string>

namespace oh {

/// Exit codes of the orehold command, one per kind of failure.
enum ExitCode : int {
    exit_ok = 0,
    exit_bad_input = 2,    ///< InputError: the user's file, flag or checkpoint is wrong
    exit_run_failed = 3,   ///< SimulationError: blow-up, non-finite state
    exit_output_failed = 4, ///< OutputError: a result file could not be written
    exit_expectation_failed = 5, ///< the run finished, one of the scenario's [[expect]] failed
    exit_interrupted = 130, ///< SIGINT / SIGTERM: a checkpoint was written
};

/// Bad input: a scenario key, a command-line value, a missing or unreadable checkpoint.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A run that went wrong: the state blew up or became non-finite.
struct SimulationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A file could not be written; the message names the path and the system's reason.
struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace oh
