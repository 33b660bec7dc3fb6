// Renumbering the particles along a space-filling curve (WorldDef::reorder_every). A lattice fill
// numbers a wide box row by row, so a disc's neighbours above and below sit a row's worth of
// particles away in every array; along the curve they sit close, and the contact stage's reads
// stay in cache. The state is the same under new numbers, every pair with its springs; only the
// order of each particle's force sum changes (rounding).
#include <fmt/format.h>

#include "errors.h"
#include "space_filling_curve.h"
#include "world.h"

namespace oh {

void World::checkReorder(const Particles& p) const
{
    if (reorder_every_ > 0 && !p.shapes.empty())
        throw InputError(fmt::format("world.reorder_every = {}: polygons cannot be reordered (their contact "
                                     "features would not carry over); allowed with polygons: 0",
                                     reorder_every_));
}

std::vector<int32_t> World::curveOrder() const
{
    // Cells of about a mean diameter: a cell then holds one or two discs.
    double sum = 0.0;
    for (double r : p_.radius) sum += r;
    return zOrder(p_.pos, 2.0 * sum / double(p_.size()), ids_);
}

std::vector<int32_t> World::permuteParticles(const std::vector<int32_t>& order)
{
    forEachParticleArray(p_, p_, [&](auto& a, const auto&) {
        const auto old = a;
        for (size_t k = 0; k < order.size(); ++k) a[k] = old[size_t(order[k])];
    });
    const std::vector<int32_t> old_ids = ids_;
    std::vector<int32_t> new_index(order.size());
    for (size_t k = 0; k < order.size(); ++k) {
        ids_[k] = old_ids[size_t(order[k])];
        new_index[size_t(order[k])] = int32_t(k);
    }
    return new_index;
}

void World::reorderAlongCurve()
{
    const std::vector<int32_t> order = curveOrder();
    const std::vector<int32_t> new_index = permuteParticles(order);
    // The tree keeps its proxies (a rebuild costs as much as many steps): each names its body anew.
    const std::vector<int> old_proxy = particle_proxy_;
    for (size_t k = 0; k < order.size(); ++k) particle_proxy_[k] = old_proxy[size_t(order[k])];
    broadphase_.renumberParticles(particle_proxy_);
    contacts_.renumber(new_index);
    contact_energy_.clear();  // its entries belonged to the old lists, as after a restore
    slices_dirty_ = true;
}

} // namespace oh
