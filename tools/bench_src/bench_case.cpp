#include "bench_case.h"

#include <algorithm>
#include <cmath>
#include <numeric>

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

Particles tiledBoxes(const Particles& box, int copies)
{
    const double band = 2 * *std::max_element(box.radius.begin(), box.radius.end());
    std::vector<size_t> order(box.size() * size_t(copies));
    std::iota(order.begin(), order.end(), size_t(0));
    const auto x = [&](size_t k) { return box.pos[k % box.size()].x() + kBoxWidth_m * double(k / box.size()); };
    const auto row = [&](size_t k) { return std::floor(box.pos[k % box.size()].y() / band); };
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return row(a) != row(b) ? row(a) < row(b) : x(a) < x(b);
    });
    Particles out;
    for (size_t k : order) {
        out.appendFrom(box, k % box.size());
        out.pos.back().x() = x(k);
    }
    return out;
}

std::vector<WallDef> benchWalls(int copies)
{
    return boxWalls(kBoxWidth_m * copies, kBoxHeight_m, false);
}

} // namespace oh
