#pragma once
// The World's energy balance (adapters/energy_balance.h) as series.csv columns and as
// summary.json's results.energy.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "world.h"

namespace oh {

/// The balance's columns of series.csv, in the order energySeriesValues() gives them.
const std::vector<std::string>& energySeriesColumns();
std::vector<double> energySeriesValues(const World& w);

/// Totals, states now, the residual, its scale and their ratio, with the definitions.
nlohmann::json energyResultsJson(const World& w);

} // namespace oh
