#include "render/camera.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/errors.hpp"

namespace sievelab::render {
namespace {

Vec3d centre(const Bounds& b) {
  return {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
}

double half_diagonal(const Bounds& b) {
  double s = 0;
  for (int a = 0; a < 3; ++a) s += (b.hi[a] - b.lo[a]) * (b.hi[a] - b.lo[a]);
  return 0.5 * std::sqrt(s);
}

// Distance at which a sphere of radius r fills the narrower of the two fields of view (with 5 % margin).
double fit_distance(double r, double fov_deg, double aspect) {
  const double half_v = 0.5 * fov_deg * M_PI / 180;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  return 1.05 * r / std::sin(std::min(half_v, half_h));
}

Camera looking_from(const Bounds& b, Vec3d dir, double aspect) {
  Camera c;
  const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  const Vec3d t = centre(b);
  const double d = fit_distance(half_diagonal(b), c.fov_deg, aspect);
  c.target = t;
  for (int a = 0; a < 3; ++a) c.eye[a] = t[a] + d * dir[a] / n;
  return c;
}

}  // namespace

std::string scene_camera_preset(const nlohmann::json& p) {
  if (!p.is_object()) return "packing-box";
  if (p.contains("deck") && p["deck"].is_object() && !p["deck"].empty()) return "screen-side";
  if (p.contains("walls") && p["walls"].is_object())
    for (const auto& [name, w] : p["walls"].items())
      if (w.is_object() && w.value("type", "") == "cylinder") return "bed-cutaway";
  return "packing-box";
}

std::vector<std::string> camera_preset_names() { return {"packing-box", "bed-cutaway", "screen-side", "top"}; }

Camera camera_preset(const std::string& name, const Bounds& b, double aspect) {
  const Vec3d t = centre(b);
  const Vec3d ext{b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]};
  if (name == "packing-box") return looking_from(b, {0.55, -0.85, 0.6}, aspect);
  if (name == "bed-cutaway") {
    Camera c = looking_from(b, {0.0, -1.0, 0.3}, aspect);
    c.cut = CutPlane{t, {0, -1, 0}};  // the half towards the camera (y below the centre) is removed
    return c;
  }
  if (name == "screen-side") {
    Camera c;
    c.orthographic = true;
    c.target = t;
    // From +x looking towards -x: +y (the feed end at y = 0 towards the discharge) runs left to right.
    c.eye = {b.hi[0] + 2 * std::max({ext[0], ext[1], ext[2]}), t[1], t[2]};
    c.ortho_height = 1.05 * std::max(ext[2], ext[1] / aspect);
    return c;
  }
  if (name == "top") {
    Camera c;
    c.orthographic = true;
    c.target = t;
    c.eye = {t[0], t[1], b.hi[2] + 2 * std::max({ext[0], ext[1], ext[2]})};
    c.up = {0, 1, 0};
    c.ortho_height = 1.05 * std::max(ext[1], ext[0] / aspect);
    return c;
  }
  throw InputError("unknown camera preset '" + name + "' (known: packing-box, bed-cutaway, screen-side, top)");
}

namespace {

std::string where(const std::string& path, const toml::node& n, const std::string& key) {
  return path + ":" + std::to_string(n.source().begin.line) + ": camera." + key + ": ";
}

double number(const std::string& path, const toml::node& n, const std::string& key) {
  if (const auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer()) && std::isfinite(*v)) return *v;
  throw InputError(where(path, n, key) + "expected a number");
}

Vec3d vector3(const std::string& path, const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) throw InputError(where(path, n, key) + "expected an array of 3 numbers");
  Vec3d v;
  for (std::size_t i = 0; i < 3; ++i) v[i] = number(path, *a->get(i), key);
  return v;
}

}  // namespace

Camera load_camera_toml(const std::string& path, const Bounds& bounds, double aspect) {
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  for (const auto& [k, v] : doc)
    if (k.str() != "camera")
      throw InputError(path + ":" + std::to_string(v.source().begin.line) + ": " + std::string(k.str()) +
                       ": unknown key; a camera file holds a [camera] table");
  const toml::table* cam = doc["camera"].as_table();
  if (!cam) throw InputError(path + ": no [camera] table");
  std::string preset = "packing-box";
  if (const toml::node* p = cam->get("preset")) {
    if (!p->is_string()) throw InputError(where(path, *p, "preset") + "expected a string");
    preset = **p->as_string();
  }
  Camera c = camera_preset(preset, bounds, aspect);
  std::optional<Vec3d> cut_point, cut_normal;
  for (const auto& [key, node] : *cam) {
    const std::string k(key.str());
    if (k == "preset") continue;
    if (k == "eye") c.eye = vector3(path, node, k);
    else if (k == "target") c.target = vector3(path, node, k);
    else if (k == "up") c.up = vector3(path, node, k);
    else if (k == "fov_deg") {
      c.fov_deg = number(path, node, k);
      if (!(c.fov_deg > 0 && c.fov_deg < 180)) throw InputError(where(path, node, k) + "must be in (0, 180)");
    } else if (k == "orthographic") {
      if (!node.is_boolean()) throw InputError(where(path, node, k) + "expected true or false");
      c.orthographic = **node.as_boolean();
    } else if (k == "ortho_height") {
      c.ortho_height = number(path, node, k);
      if (!(c.ortho_height > 0)) throw InputError(where(path, node, k) + "must be > 0");
    } else if (k == "cut_point") cut_point = vector3(path, node, k);
    else if (k == "cut_normal") cut_normal = vector3(path, node, k);
    else
      throw InputError(where(path, node, k) + "unknown key; allowed here: cut_normal, cut_point, eye, fov_deg, "
                                              "orthographic, ortho_height, preset, target, up");
  }
  if (cut_point || cut_normal) {
    if (!cut_point || !cut_normal) throw InputError(path + ": camera: cut_point and cut_normal go together");
    c.cut = CutPlane{*cut_point, *cut_normal};
  }
  double d = 0;
  for (int a = 0; a < 3; ++a) d += (c.eye[a] - c.target[a]) * (c.eye[a] - c.target[a]);
  if (!(d > 0)) throw InputError(path + ": camera: eye and target coincide");
  return c;
}

}  // namespace sievelab::render
