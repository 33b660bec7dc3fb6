#include "cairo_files.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>
#include <memory>
#include <ostream>

#include "atomic_file.h"

namespace oh {
namespace {

struct CairoFree {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
    void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, CairoFree>;
using Context = std::unique_ptr<cairo_t, CairoFree>;

void check(cairo_status_t status, const std::string& path)
{
    if (status != CAIRO_STATUS_SUCCESS)
        throw OutputError(fmt::format("output file '{}': cairo: {}", path, cairo_status_to_string(status)));
}

/// Cairo's write callback onto the atomic writer's stream.
cairo_status_t toStream(void* closure, const unsigned char* data, unsigned int length)
{
    auto& out = *static_cast<std::ostream*>(closure);
    out.write(reinterpret_cast<const char*>(data), length);
    return out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void paint(cairo_surface_t* surface, const std::function<void(cairo_t*)>& draw, const std::string& path)
{
    Context cr(cairo_create(surface));
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    draw(cr.get());
    check(cairo_status(cr.get()), path);
}

} // namespace

void writeCairoPicture(int width, int height, const std::function<void(cairo_t*)>& draw,
                       const std::string& png_path, const std::string& svg_path)
{
    if (!png_path.empty()) {
        Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
        check(cairo_surface_status(s.get()), png_path);
        paint(s.get(), draw, png_path);
        writeFileAtomically(png_path, [&](std::ostream& out) {
            check(cairo_surface_write_to_png_stream(s.get(), toStream, &out), png_path);
        });
    }
    if (!svg_path.empty()) {
        writeFileAtomically(svg_path, [&](std::ostream& out) {
            Surface s(cairo_svg_surface_create_for_stream(toStream, &out, width, height));
            paint(s.get(), draw, svg_path);
            cairo_surface_finish(s.get()); // flushes the SVG to the stream
            check(cairo_surface_status(s.get()), svg_path);
        });
    }
}

} // namespace oh
