#pragma once
// The processes of a sweep: each run is `orehold run` (or `orehold resume` where an interrupted run
// left a checkpoint) of this same binary, its output going to log.txt in its folder.
#include <string>
#include <sys/types.h>
#include <vector>

#include "sweep/sweep_plan.h"

namespace oh {

/// This program's own path, for the command lines (--emit) and the children's argv[0].
std::string selfExecutable();

/// The command that carries out `run` in `dir` (absolute paths).
std::vector<std::string> childArgv(const std::string& exe, const std::string& file, const PlannedRun& run,
                                   const std::string& dir);

/// One shell line for --emit: makes the folder, runs, sends the output to its log.txt.
std::string shellLine(const std::vector<std::string>& argv, const std::string& dir);

/// Starts this same program image (/proc/self/exe: still the sweep's build if the file has been
/// rebuilt meanwhile) with argv, stdout and stderr appended to log_path. Throws std::runtime_error.
pid_t spawnSelfLogged(const std::vector<std::string>& argv, const std::string& log_path);

/// A child that has ended, without blocking: its pid and exit code (128 + signal if killed), or
/// false when none has.
bool reapFinished(pid_t& pid, int& exit_code);

} // namespace oh
