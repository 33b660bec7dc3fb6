#pragma once
// The scene the output tests write: 50 discs dropped into an open 0.1 m x 0.2 m box for 0.05 s,
// long enough for the lower rows to land and press on each other (touching contacts to draw);
// and a smaller scene of discs and polygons.
#include <utility>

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

/// A mixed scene: 24 particles in four rows in the same open box, every other one a regular
/// polygon (3 to 8 sides, turned by various angles), the rest discs, all with the area of a
/// 4 mm disc, settled for 0.2 s onto the floor. Polygons need rolling = "none".
inline World outputPolygonScene()
{
    Particles p;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 6; ++col) {
            const int k = 6 * row + col;
            const Vec2 c(0.012 + 0.015 * col + 0.002 * (row % 2), 0.0075 + 0.014 * row);
            if (k % 2) p.addPolygon(c, regularPolygon(3 + (k / 2) % 6, 4e-3, 0.2 * k), 3000);
            else p.addDisc(c, 4e-3, 3000);
        }
    WorldDef def;
    def.contact.rolling = "none";
    World w(def, std::move(p), boxWalls(0.1, 0.2, false));
    w.advanceTo(0.2);
    return w;
}

/// How many of w's particles are polygons.
inline size_t polygonCount(const World& w)
{
    size_t n = 0;
    for (size_t i = 0; i < w.particles().size(); ++i) n += !w.particles().isDisc(i);
    return n;
}

} // namespace oh::test
