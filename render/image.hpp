#pragma once
// An 8-bit RGB image, rows from the top.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sievelab::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 at the top
  const std::uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

}  // namespace sievelab::render
