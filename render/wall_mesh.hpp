#pragma once
// Triangles for the walls of a scene (plane, rectangle, cylinder), front faces towards the particles.
#include <array>
#include <vector>

#include "render/camera.hpp"
#include "render/draw_list.hpp"

namespace sievelab::render {

// The part of the plane through `point` with normal `normal` that lies over the box (the box's corners
// projected onto the plane, their bounding rectangle in the plane).
void add_plane(std::vector<Vertex>& out, const Vec3d& point, const Vec3d& normal, const Bounds& box, const Rgb& color);
// A rectangle; its front face is u x w.
void add_rectangle(std::vector<Vertex>& out, const Vec3d& centre, const Vec3d& u, const Vec3d& w, double half_u,
                   double half_w, const Rgb& color);
// The inside of a cylinder from axial position t0 to t1 (from axis_point along axis), `segments` facets.
void add_cylinder(std::vector<Vertex>& out, const Vec3d& axis_point, const Vec3d& axis, double radius, double t0,
                  double t1, const Rgb& color, int segments = 96);
// The 12 edges of a box as lines.
void add_box_lines(std::vector<Vertex>& out, const Bounds& box, const Rgb& color);

}  // namespace sievelab::render
