#pragma once
// Cairo pictures written as PNG and SVG files, each atomically (atomic_file.h): one drawing
// callback paints both surfaces, so the two files show the same picture.
#include <functional>
#include <string>

typedef struct _cairo cairo_t;

namespace oh {

/// Paints `draw` on a width x height px page and writes it to png_path and svg_path (either may
/// be empty to skip it). Throws OutputError naming the path when Cairo or the file system fails.
void writeCairoPicture(int width, int height, const std::function<void(cairo_t*)>& draw,
                       const std::string& png_path, const std::string& svg_path);

} // namespace oh
