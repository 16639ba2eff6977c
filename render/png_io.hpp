#pragma once
// PNG files through libpng: 8-bit RGB, written atomically (core/io/atomic_write.hpp).
#include <string>

#include "render/image.hpp"

namespace sievelab::render {

// Throws std::runtime_error naming the path when writing fails (no file is left under `path` then).
void write_png(const std::string& path, const Image& image);

// Reads any 8- or 16-bit PNG as RGB (alpha dropped, grey expanded). Throws InputError naming the path.
Image read_png(const std::string& path);

}  // namespace sievelab::render
