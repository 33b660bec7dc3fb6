#pragma once
// Reading named materials ([materials.NAME]), the pairs given explicitly ([[material_pairs]]),
// the walls' materials and the particle families ([[particles.family]]).
#include "scenario/scenario.h"
#include "scenario/toml_reader.h"

namespace oh {

/// [materials] and [[material_pairs]], after [material] and [contact] (a material's keys default
/// to [material]'s; its interaction keys are read only where the contact law uses them).
void readMaterials(Section materials, std::vector<Section> pairs, ScenarioDef& sc);
/// wall_material and [container.wall_materials] of `container` for the walls named `walls`.
void readWallMaterials(Section& container, ContainerDef& c, const std::vector<std::string>& walls,
                       const std::vector<NamedMaterial>& materials);
/// [particles] material and [[particles.family]] (after the particles' own sizes and fill);
/// with families, sc.sizes becomes their mixture.
void readFamilies(Section& particles, ScenarioDef& sc);
/// Does the chosen sub-model read this [contact] key? If not, the reader notes which choice it
/// belongs to (`valid only with rolling = "constant_torque" or "epsd"`) should the file give it.
bool usedHere(Section& s, const ContactParameter& p, const ContactLawDef& c);
/// The radii of a [particles] or [[particles.family]] table.
void readSizes(Section& s, SizeDistributionDef& d);
/// The family of a particle of equivalent radius r: drawn with weights fraction x the
/// probability that the family's sizes give r (so the mixture's draw of r, then this, gives
/// each family its fraction and its own radii).
const FamilyDef& drawFamily(const std::vector<FamilyDef>& families, double r_m, Rng& rng);

} // namespace oh
