#pragma once
// Progress reporting: a bar redrawn in place on a terminal, plain periodic lines otherwise.
#include <cstddef>

namespace oh {

struct ProgressInfo {
    const char* phase = "";
    double t_s = 0;
    double t_end_s = 0;          ///< NaN while unknown (settling)
    double steps_per_s = 0;
    double dt_s = 0;
    double kinetic_energy_j_m = 0;
    size_t particles = 0;
};

bool isTerminal();
void printProgress(const ProgressInfo& info, bool tty);
/// Ends the in-place bar line (a newline on a terminal).
void finishProgressLine();

} // namespace oh
