#pragma once
// A figure of the world as in a paper: walls, discs coloured by a field, a radius line showing
// each disc's rotation, force chains, a colour bar and the simulated time; optionally pressure bars
// on the walls. World y points up.
#include <string>
#include <vector>

#include "wall_sensors.h"
#include "world.h"

namespace oh {

struct SnapshotDef {
    int width_px = 1000;               ///< image width; the height follows the scene's aspect
    std::string color_by = "speed";    ///< speed | contact_count | locked | radius | force
    bool force_chains = true;          ///< lines between touching centres, width ~ normal force
    /// The view turned by this angle about view_pivot_m (a hold frame's hold shown as it lies).
    double view_angle_rad = 0;
    Vec2 view_pivot_m = Vec2::Zero();
    /// Per wall (the World's order), when given: a bar per bin outside the wall, its length the
    /// bin's normal pressure; the longest is 12 % of the scene and its value is in the caption.
    std::vector<WallProfile> wall_pressure;
    std::string caption;               ///< a second title line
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
