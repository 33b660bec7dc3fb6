#include "run_page.h"

#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <type_traits>

#include "run_page_html.h" // generated from page/index.html: kRunPageHtml
#include "snapshot.h"

namespace oh {
namespace {

using Out = std::back_insert_iterator<std::string>;

/// A finite number in 6 significant digits; JavaScript has no literal for the others.
void number(Out out, double v)
{
    if (std::isfinite(v)) fmt::format_to(out, "{:.6g}", v);
    else fmt::format_to(out, "null");
}

template <class F>
void array(Out out, const char* key, size_t n, F value)
{
    fmt::format_to(out, "\"{}\":[", key);
    for (size_t i = 0; i < n; ++i) {
        if (i) *out++ = ',';
        number(out, value(i));
    }
    fmt::format_to(out, "],\n");
}

} // namespace

const std::string& runPageHtml()
{
    static const std::string html = kRunPageHtml;
    return html;
}

std::string pageFramePath(int index) { return fmt::format("frames/frame_{:05d}.js", index); }

std::string pageFrameIndexJs(int count) { return fmt::format("OREHOLD.frameIndex({});\n", count); }

std::string pageFrameJs(const World& w, int index)
{
    const Particles& p = w.particles();
    const size_t n = p.size();
    std::string s;
    Out out(s);
    fmt::format_to(out, "OREHOLD.frame({}, {{\"t\":", index);
    number(out, w.time());
    fmt::format_to(out, ",\n");
    array(out, "x", n, [&](size_t i) { return p.pos[i].x(); });
    array(out, "y", n, [&](size_t i) { return p.pos[i].y(); });
    array(out, "r", n, [&](size_t i) { return p.radius[i]; });
    array(out, "a", n, [&](size_t i) { return p.angle[i]; });
    fmt::format_to(out, "\"fields\":{{\n");
    array(out, "speed", n, [&](size_t i) { return p.vel[i].norm(); });
    array(out, "contacts", n, [&](size_t i) { return double(p.contact_count[i]); });
    const std::vector<double> load = contactLoad(w);
    array(out, "load", n, [&](size_t i) { return load[i]; });
    array(out, "radius", n, [&](size_t i) { return p.radius[i]; });
    array(out, "locked", n, [&](size_t i) { return double(p.locked[i]); });
    s.erase(s.size() - 2); // the last ",\n"
    fmt::format_to(out, "}},\n\"poly\":[");
    // A polygon: its particle index, then its vertices x0, y0, x1, y1, ... (they turn with it).
    bool first = true;
    for (size_t i = 0; i < n; ++i) {
        if (p.isDisc(i)) continue;
        fmt::format_to(out, "{}[{}", first ? "" : ",", i);
        first = false;
        for (int k = 0; k < p.shapes[p.shape[i]].count; ++k) {
            const Vec2 v = p.vertex(i, k);
            *out++ = ',', number(out, v.x()), *out++ = ',', number(out, v.y());
        }
        *out++ = ']';
    }
    // Every wall, in the World's order (wall contacts refer to it), with 1 for active, 0 removed.
    fmt::format_to(out, "],\n\"walls\":[");
    first = true;
    for (const WallState& ws : w.wallStates()) {
        fmt::format_to(out, "{}[", first ? "" : ",");
        first = false;
        number(out, ws.a.x()), *out++ = ',', number(out, ws.a.y()), *out++ = ',';
        number(out, ws.b.x()), *out++ = ',', number(out, ws.b.y()), fmt::format_to(out, ",{}]", ws.active ? 1 : 0);
    }
    // Touching contacts: particle pairs as i, j, f_n; wall contacts as i, wall, contact x, y, f_n.
    const auto touching = [&](const char* key, const auto& list) {
        fmt::format_to(out, "],\n\"{}\":[", key);
        bool none_yet = true;
        for (const auto& c : list) {
            if (!c.touching) continue;
            fmt::format_to(out, "{}{},{},", none_yet ? "" : ",", c.i, c.j);
            none_yet = false;
            if constexpr (std::is_same_v<std::decay_t<decltype(c)>, WallContact>)
                number(out, c.point.x()), *out++ = ',', number(out, c.point.y()), *out++ = ',';
            number(out, c.f_n);
        }
    };
    touching("chains", w.contacts().particle);
    touching("wallChains", w.contacts().wall);
    fmt::format_to(out, "]}});\n");
    return s;
}

} // namespace oh
