#include "sweep/sweep_forecast.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "errors.h"
#include "run/limits.h"
#include "scenario/scenario.h"

namespace oh {

SweepForecast sweepForecast(const std::vector<Forecast>& runs, int at_once, int cores)
{
    SweepForecast out;
    for (const Forecast& f : runs) out.wall_s += f.wall_s, out.longest_s += f.wall_longest_s;
    // Each run has one thread: as many go side by side as there are runs, jobs and cores.
    const double side_by_side = std::max(1, std::min({at_once, cores, int(runs.size())}));
    out.wall_s /= side_by_side;
    out.longest_s /= side_by_side;
    return out;
}

SweepForecast forecastSweep(const std::string& file, const std::vector<PlannedRun>& runs, int at_once, int cores)
{
    std::map<std::vector<std::pair<std::string, std::string>>, std::optional<Forecast>> by_values;
    std::vector<Forecast> each;
    int not_forecast = 0;
    for (const PlannedRun& r : runs) {
        auto it = by_values.find(r.sets);
        if (it == by_values.end()) {
            std::optional<Forecast> f;
            try {
                f = preflight(loadScenario(file, runSets(r)), INFINITY).forecast;
            } catch (const InputError&) {
            } catch (const SimulationError&) {
            }
            it = by_values.emplace(r.sets, f).first;
        }
        if (it->second) each.push_back(*it->second);
        else not_forecast += 1;
    }
    SweepForecast out = sweepForecast(each, at_once, cores);
    out.calibrations = int(by_values.size());
    out.not_forecast = not_forecast;
    return out;
}

} // namespace oh
