#pragma once
// The scene the output tests write: 50 discs dropped into an open 0.1 m x 0.2 m box for 0.05 s,
// long enough for the lower rows to land and press on each other (touching contacts to draw).
#include "packing.h"
#include "world.h"

namespace oh::test {

inline World outputScene()
{
    LatticeFillDef fill;
    fill.x_max_m = 0.1;
    fill.y_max_m = 0.2;
    fill.count = 50;
    World w(WorldDef{}, latticeFill(fill, SizeDistributionDef{}), boxWalls(0.1, 0.2, false));
    w.advanceTo(0.05);
    return w;
}

} // namespace oh::test
