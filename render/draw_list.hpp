#pragma once
// What a renderer draws, in world coordinates (m): spheres (one instanced draw call), triangles (walls,
// cylinders, the deck), flat 2D polygons (superellipse outlines) and lines.
#include <array>
#include <vector>

#include "render/colormap.hpp"

namespace sievelab::render {

struct SphereItem {
  std::array<float, 3> centre;
  float radius;
  Rgb color;
};

struct Vertex {
  std::array<float, 3> position;
  std::array<float, 3> normal;  // the side facing the particles; (0,0,0): unlit (flat colour)
  Rgb color;
};

struct DrawList {
  std::vector<SphereItem> spheres;
  std::vector<Vertex> triangles;  // 3 per triangle; front face (counter-clockwise) faces the particles
  std::vector<Vertex> lines;      // 2 per segment, unlit
  Rgb background{1.0f, 1.0f, 1.0f};
  bool cull_back_faces = true;    // walls are seen from inside the container only

  // The box holding everything drawn (for camera presets and depth range).
  void bounds(std::array<double, 3>& lo, std::array<double, 3>& hi) const;
};

}  // namespace sievelab::render
