#pragma once
// fill_state.bin: a run's state at the moment its fill has settled (output.fill_state = true),
// from which other runs of the same fill begin (procedure.start_from) instead of filling again:
// the tilt angles of one packing, the roll amplitudes of one loaded hold. A run so started goes on
// bit for bit as the run that filled and went on (tests/test_fill_state.cpp). Only the keys that
// act after the fill may differ between the two scenarios; the file carries the rest (its stamp)
// so that a difference is named, not just refused.
#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace oh {

/// The keys of scenarioJson that act only after the fill (events, the window, the motion, the
/// pictures, ...): anything else shapes the packing and must match.
extern const char* const kAfterFillKeys[];

/// The scenario as its fill sees it: scenarioJson less kAfterFillKeys.
nlohmann::json fillStamp(const ScenarioDef& sc);

/// "key: A in the fill, B here; ..." for the keys (dotted paths, at most 4 named, then a count)
/// where two stamps differ; empty when they agree. A key set by hand can change derived ones
/// (particles.count moves the container's walls), so all are listed.
std::string differences(const nlohmann::json& fill, const nlohmann::json& here);

} // namespace oh
