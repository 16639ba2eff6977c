#pragma once
// What to draw for a sievelab snapshot: its spheres, coloured by size class, speed or a per-particle
// field, and the walls of its scene (planes, rectangles, cylinders, at their vibrated position at the
// snapshot's time) taken from the resolved scene a run directory's summary.json records under
// "parameters"; the perforated decks of screen scenes ([deck.<name>], render/deck_mesh.hpp); the domain
// box as thin lines.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>

#include "core/io/h5md.hpp"
#include "render/camera.hpp"
#include "render/draw_list.hpp"

namespace sievelab::render {

struct ColorSpec {
  // "class" (palette by class id), or a field on a colour map: "speed" (|v|, m/s), "radius" (m),
  // "height" (z, m), "force" (|F|, N), "spin" (|omega|, 1/s), "id".
  std::string by = "class";
  std::string map = "viridis";
  std::optional<std::pair<double, double>> range;  // default: the frame's min..max (speed: 0..max)
};

struct SnapshotDrawing {
  DrawList list;
  Bounds bounds;                        // the domain box
  Bounds particle_bounds;               // the box around the spheres (camera presets fit it); domain if none
  std::pair<double, double> range{0, 0};  // the value range mapped (fields only)
  std::string unit;                      // of the field
  std::vector<std::string> warnings;     // parts of the scene that could not be drawn
};

// Throws InputError for an unknown colouring, a bad range or malformed wall parameters (naming the wall).
SnapshotDrawing draw_snapshot(const ParticleFrame& frame, const nlohmann::json& parameters, const ColorSpec& color,
                              bool box_lines = true);

// Names accepted by ColorSpec::by.
std::vector<std::string> color_fields();

}  // namespace sievelab::render
