#include "contact_list.h"

#include <algorithm>
#include <type_traits>
#include <fmt/format.h>

#include "errors.h"

namespace oh {

void ContactList::dropWall(int w)
{
    wall.erase(std::remove_if(wall.begin(), wall.end(), [&](const WallContact& c) { return c.j == w; }), wall.end());
}

void ContactList::renumber(const std::vector<int32_t>& new_index)
{
    for (Contact& c : particle) {
        c.i = new_index[size_t(c.i)];
        c.j = new_index[size_t(c.j)];
        if (c.i < c.j) continue;
        // The bodies swap places: the relative spin (omega_i - omega_j) turns over, and with it
        // the rolling spring; the tangential slip (v_j - v_i along the perpendicular of the
        // normal i towards j), its spring and f_t (on j, along that perpendicular) do not.
        // (Polygons are never renumbered, World::checkReorder: xi[1] is a rolling spring here.)
        std::swap(c.i, c.j);
        c.theta_r() = -c.theta_r();
    }
    for (WallContact& c : wall) c.i = new_index[size_t(c.i)];
    std::sort(particle.begin(), particle.end(), byPair);
    std::sort(wall.begin(), wall.end(), byPair);
}

void ContactList::restoreHistory(const std::vector<Contact>& saved_particle,
                                 const std::vector<WallContact>& saved_wall)
{
    auto overlay = [](auto& list, const auto& saved) {
        size_t k = 0;
        for (const auto& s : saved) {
            if (!s.touching) continue;
            while (k < list.size() && (list[k].i < s.i || (list[k].i == s.i && list[k].j < s.j))) ++k;
            if (k == list.size() || list[k].i != s.i || list[k].j != s.j)
                throw SimulationError(fmt::format("restoring contacts: pair ({}, {}) is touching in the "
                                                  "saved state but absent from the broadphase", s.i, s.j));
            auto& c = list[k];
            c.xi[0] = s.xi[0], c.xi[1] = s.xi[1];
            c.feature[0] = s.feature[0], c.feature[1] = s.feature[1];
            c.points = s.points;
            c.f_n = s.f_n;
            c.f_t = s.f_t;
            if constexpr (std::is_same_v<std::decay_t<decltype(c)>, WallContact>) c.normal = s.normal, c.point = s.point;
            c.touching = true;
            c.sliding = s.sliding;
        }
    };
    overlay(particle, saved_particle);
    overlay(wall, saved_wall);
}

size_t ContactList::touchingCount() const
{
    size_t n = 0;
    for (const Contact& c : particle) n += c.touching;
    for (const WallContact& c : wall) n += c.touching;
    return n;
}

} // namespace oh
