#include "run/progress.h"

#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace oh {

bool isTerminal() { return isatty(fileno(stderr)) != 0; }

void printProgress(const ProgressInfo& p, bool tty)
{
    const double rate = p.steps_per_s * p.dt_s;  // simulated seconds per wall second
    std::string eta = "?";
    if (std::isfinite(p.t_end_s) && rate > 0) {
        const int s = int(std::max(0.0, (p.t_end_s - p.t_s) / rate));
        eta = fmt::format("{}:{:02d}", s / 60, s % 60);
    }
    if (tty) {
        std::string bar(20, ' ');
        if (std::isfinite(p.t_end_s) && p.t_end_s > 0)
            std::fill_n(bar.begin(), std::min<int>(20, int(20 * p.t_s / p.t_end_s)), '#');
        fmt::print(stderr, "\r[{}] {:<12} t = {:7.3f} s  {:8.0f} steps/s  ETA {:>6}  KE {:.2e} J/m   ", bar,
                   p.phase, p.t_s, p.steps_per_s, eta, p.kinetic_energy_j_m);
    } else {
        fmt::print(stderr, "{}: t = {:.3f} s, {:.0f} steps/s, ETA {}, kinetic energy {:.3e} J/m, {} particles\n",
                   p.phase, p.t_s, p.steps_per_s, eta, p.kinetic_energy_j_m, p.particles);
    }
    std::fflush(stderr);
}

void finishProgressLine()
{
    if (isTerminal()) fmt::print(stderr, "\n");
}

} // namespace oh
