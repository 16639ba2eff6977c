#pragma once
// Reading a scene file (TOML) into a validated SceneSpec. The format is described in docs/scene-format.md.
// Every error throws InputError with "file:line: dotted.key: what was expected (got ...)".
#include <string>
#include <vector>

#include "core/scene/scene_spec.hpp"

namespace sievelab {

// Loads the scene in `path`: its includes resolved (deep merge, included files first), then `overrides`
// ("dotted.key=value", the value in TOML syntax: "walls.floor.vibration.amplitude=0.00117",
// "scene.name=\"x\"") applied in order, then validated.
SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text: `name` stands for the file name in messages; includes resolve relative to `base_dir`.
SceneSpec parse_scene(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides = {}, const std::string& base_dir = ".");

}  // namespace sievelab
