#pragma once
// Colour maps for per-particle values and a palette for size classes.
#include <array>
#include <string>
#include <vector>

namespace sievelab::render {

using Rgb = std::array<float, 3>;  // each in [0, 1]

// A continuous map from [0, 1] to colours, piecewise linear between anchor colours.
class ColorMap {
 public:
  // "viridis" (perceptually uniform, the default), "coolwarm" (diverging), "gray"; InputError otherwise.
  static ColorMap named(const std::string& name);
  static std::vector<std::string> names();
  // t is clamped to [0, 1].
  Rgb operator()(double t) const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<Rgb> anchors_;
};

// Colour of size class `id` (a qualitative palette of 10 colours, repeating).
Rgb class_color(int id);

}  // namespace sievelab::render
