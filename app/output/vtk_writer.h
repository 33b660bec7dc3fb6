#pragma once
// ParaView input: XML VTK PolyData (.vtp, ASCII) for particles, polygon outlines, the contact
// network and walls, and .pvd collections that put the frames on a time axis. Returned as text,
// to be written with writeFileAtomically (atomic_file.h). Points are 3D with z = 0.
#include <string>
#include <utility>
#include <vector>

#include "world.h"

namespace oh {

/// One vertex per particle (disc or polygon) at its centre. Point data: radius (m; a polygon's
/// bounding radius), velocity (m/s, 3 components), omega (rad/s), contact_count, force (N/m,
/// 3 components), locked (0/1), angle (rad), is_polygon (0/1).
std::string particlesVtp(const World& w);

/// One polygon cell per polygonal particle, its points the world-frame vertices (counter-
/// clockwise). Cell data: particle_id (index in w.particles()), speed (m/s), contact_count.
/// Without polygons, an empty PolyData (no points, no cells).
std::string polygonsVtp(const World& w);

/// One line per touching contact: particle centre to particle centre, or particle centre to the
/// contact point on a wall. Cell data: normal_force, tangential_force (N/m), sliding (0/1).
std::string contactsVtp(const World& w);

/// One line per active wall at its current position. Cell data: wall (index in w.walls()).
std::string wallsVtp(const World& w);

/// A .pvd collection of (time in s, file) frames; files are relative to the .pvd's folder.
std::string pvdCollection(const std::vector<std::pair<double, std::string>>& frames);

} // namespace oh
