#pragma once
// A figure of the world as in a paper: walls, discs coloured by a field, a radius line showing
// each disc's rotation, force chains, a colour bar and the simulated time. World y points up.
#include <string>
#include <vector>

#include "world.h"

namespace oh {

struct SnapshotDef {
    int width_px = 1000;               ///< image width; the height follows the scene's aspect
    std::string color_by = "speed";    ///< speed | contact_count | locked | radius | force
    bool force_chains = true;          ///< lines between touching centres, width ~ normal force
};

/// The load each particle carries: the sum of its contacts' normal forces, N/m (its net force is
/// about zero at rest and says nothing).
std::vector<double> contactLoad(const World& w);

/// Renders to a PNG and an SVG (either path may be empty to skip it), each written atomically.
/// Throws InputError for a bad SnapshotDef (before writing anything), OutputError when a file
/// cannot be written.
void renderSnapshot(const World& w, const SnapshotDef& def, const std::string& png_path,
                    const std::string& svg_path);

} // namespace oh
