#include "contact_list.h"

#include <algorithm>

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

size_t ContactList::touchingCount() const
{
    size_t n = 0;
    for (const Contact& c : particle) n += c.touching;
    for (const Contact& c : wall) n += c.touching;
    return n;
}

} // namespace oh
