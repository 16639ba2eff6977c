#pragma once
// The camera: eye, target and up; perspective (vertical field of view) or orthographic (height of the
// view in metres); optionally a cut-away plane that removes what lies on its positive side. Presets fit
// the camera to a scene's bounds; a TOML [camera] table sets or overrides any of it.
#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sievelab::render {

using Vec3d = std::array<double, 3>;

struct Bounds {
  Vec3d lo{0, 0, 0}, hi{1, 1, 1};
};

struct CutPlane {
  Vec3d point{0, 0, 0}, normal{0, 1, 0};  // removed: dot(x - point, normal) > 0
};

struct Camera {
  Vec3d eye{0, -3, 1}, target{0, 0, 0}, up{0, 0, 1};
  double fov_deg = 30;        // vertical, perspective
  bool orthographic = false;
  double ortho_height = 1;    // m, visible height of an orthographic view
  std::optional<CutPlane> cut;
};

// Presets: "packing-box" (three-quarter view from above), "bed-cutaway" (side view of a bed with the
// front half removed), "screen-side" (orthographic side view from +x, +y to the right: a deck along y), "top"
// (orthographic, from above). InputError for another name.
Camera camera_preset(const std::string& name, const Bounds& bounds, double aspect);
std::vector<std::string> camera_preset_names();

// The preset that suits a scene (its resolved parameters, as summary.json records them): screen scenes
// (with [deck.*]) "screen-side", beds in a cylinder (percolation and segregation columns) "bed-cutaway",
// anything else "packing-box".
std::string scene_camera_preset(const nlohmann::json& parameters);

// Reads the [camera] table of a TOML file: preset (string), eye, target, up (3-vectors, m), fov_deg,
// orthographic (bool), ortho_height (m), cut_point, cut_normal (3-vectors). Values not given keep the
// preset's (default "packing-box"). Unknown keys and wrong types are errors naming the file, line and key.
Camera load_camera_toml(const std::string& path, const Bounds& bounds, double aspect);

}  // namespace sievelab::render
