#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace sievelab::render {

ColorMap ColorMap::named(const std::string& name) {
  ColorMap m;
  m.name_ = name;
  if (name == "viridis") {
    // Samples of matplotlib's viridis at t = 0, 1/8, ..., 1 (van der Walt and Smith, 2015).
    m.anchors_ = {{0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                  {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                  {0.135f, 0.659f, 0.518f}, {0.267f, 0.749f, 0.441f}, {0.478f, 0.821f, 0.318f},
                  {0.741f, 0.873f, 0.150f}, {0.993f, 0.906f, 0.144f}};
  } else if (name == "coolwarm") {
    // Moreland's diverging map (2009): blue, light grey, red.
    m.anchors_ = {{0.230f, 0.299f, 0.754f}, {0.552f, 0.690f, 0.996f}, {0.865f, 0.865f, 0.865f},
                  {0.958f, 0.604f, 0.483f}, {0.706f, 0.016f, 0.150f}};
  } else if (name == "gray") {
    m.anchors_ = {{0.05f, 0.05f, 0.05f}, {0.95f, 0.95f, 0.95f}};
  } else {
    throw InputError("unknown colour map '" + name + "' (known: viridis, coolwarm, gray)");
  }
  return m;
}

std::vector<std::string> ColorMap::names() { return {"viridis", "coolwarm", "gray"}; }

Rgb ColorMap::operator()(double t) const {
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(anchors_.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), anchors_.size() - 2);
  const float f = static_cast<float>(t - static_cast<double>(i));
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = anchors_[i][k] + f * (anchors_[i + 1][k] - anchors_[i][k]);
  return c;
}

Rgb class_color(int id) {
  // A qualitative palette (Tableau 10).
  static const Rgb palette[10] = {{0.122f, 0.467f, 0.706f}, {1.000f, 0.498f, 0.055f}, {0.173f, 0.627f, 0.173f},
                                  {0.839f, 0.153f, 0.157f}, {0.580f, 0.404f, 0.741f}, {0.549f, 0.337f, 0.294f},
                                  {0.890f, 0.467f, 0.761f}, {0.498f, 0.498f, 0.498f}, {0.737f, 0.741f, 0.133f},
                                  {0.090f, 0.745f, 0.812f}};
  return palette[((id % 10) + 10) % 10];
}

}  // namespace sievelab::render
