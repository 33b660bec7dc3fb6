#include "contact_list.h"

#include <algorithm>
#include <fmt/format.h>

#include "errors.h"

namespace oh {

void ContactList::dropWall(int w)
{
    auto gone = [&](const Contact& c) {
        if (c.j != w) return false;
        keys_.erase(key(c.i, wallRef(w)));
        return true;
    };
    wall.erase(std::remove_if(wall.begin(), wall.end(), gone), wall.end());
}

void ContactList::mergeSorted(std::vector<Contact>& list, std::vector<Contact>& fresh)
{
    if (fresh.empty()) return;
    auto less = [](const Contact& a, const Contact& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; };
    std::sort(fresh.begin(), fresh.end(), less);
    const size_t old = list.size();
    list.insert(list.end(), fresh.begin(), fresh.end());
    std::inplace_merge(list.begin(), list.begin() + old, list.end(), less);
}

void ContactList::restoreHistory(const std::vector<Contact>& saved_particle,
                                 const std::vector<Contact>& saved_wall)
{
    auto overlay = [](std::vector<Contact>& list, const std::vector<Contact>& saved) {
        size_t k = 0;
        for (const Contact& s : saved) {
            if (!s.touching) continue;
            while (k < list.size() && (list[k].i < s.i || (list[k].i == s.i && list[k].j < s.j))) ++k;
            if (k == list.size() || list[k].i != s.i || list[k].j != s.j)
                throw SimulationError(fmt::format("restoring contacts: pair ({}, {}) is touching in the "
                                                  "saved state but absent from the broadphase", s.i, s.j));
            Contact& c = list[k];
            c.xi[0] = s.xi[0], c.xi[1] = s.xi[1];
            c.feature[0] = s.feature[0], c.feature[1] = s.feature[1];
            c.points = s.points;
            c.theta_r = s.theta_r;
            c.f_n = s.f_n;
            c.f_t = s.f_t;
            c.normal = s.normal;
            c.point = s.point;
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
    for (const Contact& c : wall) n += c.touching;
    return n;
}

} // namespace oh
