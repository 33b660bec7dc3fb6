#pragma once
// The packings orehold_bench times (README.md, "Speed"): the paper's 400 mm box filled from a
// lattice and settled, and that settled box copied side by side into a wider box.
#include <string>
#include <vector>

#include "world.h"

namespace oh {

struct BenchCase {
    int particles = 2800;        ///< in the 400 mm box (the lattice's count)
    std::string shape = "disc";  ///< disc | pentagon | hexagon | octagon | irregular
    std::string law = "paper";   ///< paper: WorldDef's law; lammps: as the LAMMPS deck can express it
    double settle_s = 1.5;       ///< simulated settling of the box, s
    int copies = 1;              ///< wide case: settled boxes side by side (1: the box itself)
    bool energy = false;         ///< WorldDef::energy_balance
    int reorder_every = 0;       ///< WorldDef::reorder_every (0: never; discs only)
};

/// The law and flags of the case on `threads` threads.
WorldDef benchWorldDef(const BenchCase& c, int threads);

/// The box's lattice of c.particles, released (not settled) in the 400 mm box.
Particles benchLattice(const BenchCase& c);

struct TiledBoxes {
    Particles particles;
    ContactList springs;  ///< the tiles' contacts with their springs (World::restore's lists)
};

/// `copies` of a settled 400 mm box side by side, each in its own 400 mm cell (box i shifted by
/// i x 0.4 m), in the order a lattice release across the whole width leaves them: bands one
/// largest diameter high, bottom up, each from left to right (no locality the box's own order
/// would lend). Each tile keeps the box's contacts and springs (`springs`, sorted for
/// World::restore), so the wide bed is as settled as the box at every size: what changes with
/// the size is the cost of the bookkeeping, not the work of the contacts.
TiledBoxes tiledBoxes(const Particles& box, const ContactList& springs, int copies);

/// The walls of `copies` cells 0.4 m wide, 2 m high, open at the top: the bottom across them
/// all, then the vertical walls at x = 0, 0.4 m, ..., copies x 0.4 m (one between two cells).
std::vector<WallDef> benchWalls(int copies);

} // namespace oh
