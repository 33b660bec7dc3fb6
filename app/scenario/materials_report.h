#pragma once
// The scenario's materials, its walls' and families' choices and the pair table the contact
// stage reads, for summary.json and `orehold check`.
#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace oh {

/// Echo of [materials], [[material_pairs]], each wall's material and [[particles.family]].
nlohmann::json materialsJson(const ScenarioDef& s);
/// Every pair that can touch (particle materials among themselves and with the walls'): the
/// materials, K_n, K_t/K_n, friction, damping ratio, rolling friction.
nlohmann::json pairTableJson(const ScenarioDef& s, const ContactLaw& law);
/// The same as text, one line per pair; empty when the scenario uses only the default materials.
std::string pairTableText(const ScenarioDef& s, const ContactLaw& law);

} // namespace oh
