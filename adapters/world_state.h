#pragma once
// Saving and restoring the dynamic state of a World (checkpoints). The file holds the clock, every
// particle array and the springs of the touching contacts, in binary, exactly: a resumed run
// reproduces the uninterrupted one bit for bit. Geometry, walls and the contact law are not in it:
// they come from the scenario, which the checkpoint's folder keeps beside it.
#include <iosfwd>

#include "world.h"

namespace oh {

void writeWorldState(std::ostream& out, const World& world);

/// Reads a state written by writeWorldState into `world` (built from the same scenario).
/// Throws InputError naming `source` when the data is truncated or does not match.
void readWorldState(std::istream& in, World& world, const std::string& source);

/// The simulated time of the state that starts at the stream's position, which is left there: what
/// a reader checks its own clock against before the state is restored. Throws InputError as
/// readWorldState does for a state that is not one, or a time out of range.
double peekStateTime(std::istream& in, const std::string& source);

/// Simulated times a state may hold, s: more than any scenario reaches, and small enough that a
/// step still moves the clock.
constexpr double kMaxStateTimeS = 1e9;

} // namespace oh
