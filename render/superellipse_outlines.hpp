#pragma once
// 2D superellipses |x/a|^eta + |y/b|^eta = 1 (thesis Eq. 7.1) drawn in the plane z = 0 as filled outlines,
// coloured by orientation (theta modulo pi, on a cyclic hue wheel) or by contact count (on a colour map).
// Input: a CSV with a header naming at least x, y, a, b, eta, theta (m, m, m, m, -, rad) and, to colour by
// contacts, a `contacts` column; other columns are ignored.
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/draw_list.hpp"

namespace sievelab::render {

struct Superellipse2D {
  double x = 0, y = 0, a = 0, b = 0, eta = 2, theta = 0;
  int contacts = -1;  // -1: not given
};

// InputError naming the file, line and column for a missing column, a bad number or a shape with a, b <= 0
// or eta <= 1.
std::vector<Superellipse2D> read_superellipse_csv(const std::string& path);

// Points of the outline (counter-clockwise), `n` of them: x = a sgn(cos t)|cos t|^(2/eta),
// y = b sgn(sin t)|sin t|^(2/eta), rotated by theta and moved to (x, y).
std::vector<std::array<double, 2>> superellipse_outline(const Superellipse2D& s, int n = 96);

// by: "orientation" or "contacts"; map: a colour map name (contacts). Fills list.triangles (unlit fans)
// and list.lines (dark outlines); returns the bounds of the shapes (z = 0).
Bounds draw_superellipses(DrawList& list, const std::vector<Superellipse2D>& shapes, const std::string& by,
                          const std::string& map);

// A top view that fits `b` (orthographic, looking down -z).
Camera superellipse_camera(const Bounds& b, double aspect);

}  // namespace sievelab::render
