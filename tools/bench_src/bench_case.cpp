#include "bench_case.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <fmt/format.h>

#include "packing.h"
#include "random.h"

namespace oh {

namespace {
constexpr double kBoxWidth_m = 0.4, kBoxHeight_m = 2.0;
} // namespace

WorldDef benchWorldDef(const BenchCase& c, int threads)
{
    WorldDef def;
    // The paper's cap is for discs; a polygon's corners resist rolling by themselves.
    if (c.shape != "disc") def.contact.rolling = "none";
    if (c.law == "lammps") {
        // hertz_line is a linear spring (LAMMPS `hooke`), critical damping maps exactly to tsuji;
        // LAMMPS's linear_history resets spring + dashpot while sliding and has no rolling here.
        def.contact.rolling = "none";
        def.contact.slip_reset = "spring_dashpot";
    }
    if (c.law == "paper_reduced") {
        // The defaults before issue 9's calibration (d1f4a54's bench): the same work, side by side.
        if (c.shape == "disc") def.contact.rolling = "paper_reduced";
        def.contact.slip_reset = "spring";
    }
    def.threads = threads;
    def.energy_balance = c.energy;
    def.reorder_every = c.reorder_every;
    return def;
}

Particles benchLattice(const BenchCase& c)
{
    // Polygons reach beyond their equivalent disc: lay the lattice out for discs this much bigger
    // (an elongated irregular hexagon further than a regular polygon).
    const double bound = c.shape == "disc" ? 1.0 : c.shape == "irregular" ? 1.8 : 1.45;
    SizeDistributionDef sizes;
    sizes.r_min_m *= bound, sizes.r_max_m *= bound;
    LatticeFillDef fill;
    fill.x_max_m = kBoxWidth_m;
    fill.y_max_m = kBoxHeight_m;
    fill.count = c.particles;
    const Particles sites = latticeFill(fill, sizes);
    Particles particles;
    Rng rng(3);
    for (size_t i = 0; i < sites.size(); ++i) {
        const double r = sites.radius[i] / bound, turn = 2 * M_PI * rng.uniform();
        if (c.shape == "disc") particles.addDisc(sites.pos[i], r, fill.density_kg_m3);
        else if (c.shape == "irregular") particles.addPolygon(sites.pos[i], irregularPolygon(rng, 6, r, 1.3, 0.2), fill.density_kg_m3);
        else particles.addPolygon(sites.pos[i], regularPolygon(c.shape == "pentagon" ? 5 : c.shape == "hexagon" ? 6 : 8, r, turn), fill.density_kg_m3);
    }
    return particles;
}

TiledBoxes tiledBoxes(const Particles& box, const ContactList& springs, int copies)
{
    const size_t n = box.size();
    const double band = 2 * *std::max_element(box.radius.begin(), box.radius.end());
    std::vector<size_t> order(n * size_t(copies));
    std::iota(order.begin(), order.end(), size_t(0));
    const auto x = [&](size_t k) { return box.pos[k % n].x() + kBoxWidth_m * double(k / n); };
    const auto row = [&](size_t k) { return std::floor(box.pos[k % n].y() / band); };
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return row(a) != row(b) ? row(a) < row(b) : x(a) < x(b);
    });
    TiledBoxes out;
    std::vector<int32_t> new_index(order.size());
    for (size_t k = 0; k < order.size(); ++k) {
        out.particles.appendFrom(box, order[k] % n);
        out.particles.pos.back().x() = x(order[k]);
        new_index[order[k]] = int32_t(k);
    }
    // Tile t's contacts are the box's on particles t n + i, its walls those of cell t (the box's
    // walls are bottom, left, right; benchWalls' are the bottom, then x = 0, 0.4 m, ...).
    for (int t = 0; t < copies; ++t) {
        const int32_t shift = int32_t(n) * t;
        for (Contact c : springs.particle) {
            c.i += shift, c.j += shift;
            out.springs.particle.push_back(c);
        }
        for (WallContact c : springs.wall) {
            c.i += shift;
            if (c.j > 0) c.j += t;
            out.springs.wall.push_back(c);
        }
    }
    out.springs.renumber(new_index);
    return out;
}

std::vector<WallDef> benchWalls(int copies)
{
    std::vector<WallDef> walls = boxWalls(kBoxWidth_m, kBoxHeight_m, false);
    walls[0].p1.x() = kBoxWidth_m * copies;
    walls[2].name = "cell 1";
    for (int k = 2; k <= copies; ++k)
        walls.push_back({fmt::format("cell {}", k), Vec2(kBoxWidth_m * k, 0), Vec2(kBoxWidth_m * k, kBoxHeight_m), {}});
    return walls;
}

} // namespace oh
