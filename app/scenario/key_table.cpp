#include "scenario/key_table.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "contact_law/contact_law.h"

namespace oh {

std::string contactKeyTable()
{
    const ContactLawDef defaults;
    std::string out = "| key | default | allowed | used by | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const ContactChoice& c : contactChoices())
        out += fmt::format("| `{}` | `\"{}\"` | {} | | {} |\n", c.key, defaults.*c.value, fmt::join(c.names(), ", "), c.doc);
    for (const ContactParameter& p : contactParameters()) {
        std::string def = "absent";
        if (p.value) def = *p.unit ? fmt::format("`\"{:g} {}\"`", defaults.*p.value, p.unit) : fmt::format("`{:g}`", defaults.*p.value);
        out += fmt::format("| `{}` | {} | {} | {} | {} |\n", p.key, def, p.allowed, p.used_by, p.doc);
    }
    return out;
}

} // namespace oh
