#pragma once
// ParaView input: XML VTK PolyData (.vtp, ASCII) for particles, the contact network and walls,
// and .pvd collections that put the frames on a time axis. Returned as text, to be written with
// writeFileAtomically (atomic_file.h). Points are 3D with z = 0.
#include <string>
#include <utility>
#include <vector>

#include "world.h"

namespace oh {

/// One vertex per particle. Point data: radius (m), velocity (m/s, 3 components), omega (rad/s),
/// contact_count, force (N/m, 3 components), locked (0/1), angle (rad).
std::string particlesVtp(const World& w);

/// One line per touching contact: particle centre to particle centre, or particle centre to the
/// contact point on a wall. Cell data: normal_force, tangential_force (N/m), sliding (0/1).
std::string contactsVtp(const World& w);

/// One line per active wall at its current position. Cell data: wall (index in w.walls()).
std::string wallsVtp(const World& w);

/// A .pvd collection of (time in s, file) frames; files are relative to the .pvd's folder.
std::string pvdCollection(const std::vector<std::pair<double, std::string>>& frames);

} // namespace oh
