#include "render/wall_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace sievelab::render {
namespace {

Vec3d add(const Vec3d& a, const Vec3d& b, double s = 1) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d unit(const Vec3d& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}
std::array<float, 3> f3(const Vec3d& a) {
  return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}
// Any unit vector perpendicular to n.
Vec3d perpendicular(const Vec3d& n) {
  const Vec3d other = std::abs(n[0]) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  return unit(cross(n, other));
}

void triangle(std::vector<Vertex>& out, const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& n, const Rgb& col) {
  for (const Vec3d* p : {&a, &b, &c}) out.push_back({f3(*p), f3(n), col});
}

// Quad p, p + s t1, p + s t1 + r t2, p + r t2 with front face t1 x t2.
void quad(std::vector<Vertex>& out, const Vec3d& p00, const Vec3d& p10, const Vec3d& p11, const Vec3d& p01,
          const Vec3d& n, const Rgb& col) {
  triangle(out, p00, p10, p11, n, col);
  triangle(out, p00, p11, p01, n, col);
}

}  // namespace

void add_plane(std::vector<Vertex>& out, const Vec3d& point, const Vec3d& normal, const Bounds& box, const Rgb& color) {
  const Vec3d n = unit(normal);
  const Vec3d t1 = perpendicular(n), t2 = cross(n, t1);
  double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
  for (int i = 0; i < 8; ++i) {
    const Vec3d c{(i & 1) ? box.hi[0] : box.lo[0], (i & 2) ? box.hi[1] : box.lo[1], (i & 4) ? box.hi[2] : box.lo[2]};
    const Vec3d d = add(c, point, -1);
    lo1 = std::min(lo1, dot(d, t1));
    hi1 = std::max(hi1, dot(d, t1));
    lo2 = std::min(lo2, dot(d, t2));
    hi2 = std::max(hi2, dot(d, t2));
  }
  const auto at = [&](double a, double b) { return add(add(point, t1, a), t2, b); };
  quad(out, at(lo1, lo2), at(hi1, lo2), at(hi1, hi2), at(lo1, hi2), n, color);
}

void add_rectangle(std::vector<Vertex>& out, const Vec3d& centre, const Vec3d& u, const Vec3d& w, double half_u,
                   double half_w, const Rgb& color) {
  const Vec3d uu = unit(u), ww = unit(w), n = unit(cross(uu, ww));
  const auto at = [&](double a, double b) { return add(add(centre, uu, a), ww, b); };
  quad(out, at(-half_u, -half_w), at(half_u, -half_w), at(half_u, half_w), at(-half_u, half_w), n, color);
}

void add_cylinder(std::vector<Vertex>& out, const Vec3d& axis_point, const Vec3d& axis, double radius, double t0,
                  double t1, const Rgb& color, int segments) {
  const Vec3d a = unit(axis), e1 = perpendicular(a), e2 = cross(a, e1);
  for (int k = 0; k < segments; ++k) {
    const double p0 = 2 * M_PI * k / segments, p1 = 2 * M_PI * (k + 1) / segments;
    const auto at = [&](double phi, double t) {
      return add(add(add(axis_point, a, t), e1, radius * std::cos(phi)), e2, radius * std::sin(phi));
    };
    const double pm = 0.5 * (p0 + p1);
    const Vec3d inward{-(std::cos(pm) * e1[0] + std::sin(pm) * e2[0]), -(std::cos(pm) * e1[1] + std::sin(pm) * e2[1]),
                       -(std::cos(pm) * e1[2] + std::sin(pm) * e2[2])};
    // (axial tangent, then angular tangent) winds counter-clockwise seen from the axis (front = inside).
    quad(out, at(p0, t0), at(p0, t1), at(p1, t1), at(p1, t0), inward, color);
  }
}

void add_box_lines(std::vector<Vertex>& out, const Bounds& b, const Rgb& color) {
  const auto corner = [&](int i) {
    return Vec3d{(i & 1) ? b.hi[0] : b.lo[0], (i & 2) ? b.hi[1] : b.lo[1], (i & 4) ? b.hi[2] : b.lo[2]};
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) {
        out.push_back({f3(corner(i)), {0, 0, 0}, color});
        out.push_back({f3(corner(i | bit)), {0, 0, 0}, color});
      }
}

}  // namespace sievelab::render
