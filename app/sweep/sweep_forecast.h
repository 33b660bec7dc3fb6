#pragma once
// The forecast of a sweep: each run's (run/forecast.h), with one calibration per combination of
// the varied values (its seeds share it), summed and shared among the runs that go side by side.
#include <string>
#include <vector>

#include "run/forecast.h"
#include "sweep/sweep_plan.h"

namespace oh {

struct SweepForecast {
    double wall_s = 0;     ///< the runs' forecasts summed, over the runs side by side
    double longest_s = 0;  ///< the same of their longest (every settle phase to settle_max)
    int calibrations = 0;
    int not_forecast = 0;  ///< runs whose preflight failed (a limit, a blow-up): each will fail on its own
};

/// The runs' forecasts, at_once at a time on `cores` cores (one thread each).
SweepForecast sweepForecast(const std::vector<Forecast>& runs, int at_once, int cores);

/// The forecast of running `runs` of the scenario `file`. A run that its own preflight refuses
/// (a limit) or whose calibration blows up is left out and counted: the sweep still runs it, and
/// records its failure as for any run.
SweepForecast forecastSweep(const std::string& file, const std::vector<PlannedRun>& runs, int at_once, int cores);

} // namespace oh
