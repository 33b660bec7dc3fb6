#pragma once
// The subcommands of `orehold`. Each returns the process exit code:
// 0 done, 2 bad input, 3 the run failed (blow-up), 130 stopped by a signal (checkpoint written).
#include <string>
#include <vector>

namespace oh {

struct RunArgs {
    std::string file;
    std::vector<std::string> sets;
    std::string out_dir;
    long long seed = -1;
    double stop_at_s = -1;
    bool quiet = false;
    int serve_port = -1; ///< >= 0: serve the run folder on 127.0.0.1 at this port while it runs (0: any free one)
};

int runCommand(const RunArgs& args);
int checkCommand(const std::string& file, const std::vector<std::string>& sets);
int resumeCommand(const std::string& dir, bool quiet);

} // namespace oh
