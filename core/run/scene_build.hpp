#pragma once
// From a parsed scene (SceneSpec) to what the engine runs: the SystemSpec (box, materials and pair laws,
// walls with their vibration and class masks), the options (time step from the rule over every class,
// the largest radius), the sinks, and the particles of each insertion.
#include <vector>

#include "core/scene/insertion.hpp"
#include "core/scene/scene_spec.hpp"
#include "core/simulation.hpp"

namespace sievelab {

struct BuiltScene {
  SystemSpec system;  // no particles: they come from the insertions
  SimOptions options;
  std::vector<Sink> sinks;  // in the order of SceneSpec::sinks
};

BuiltScene build_scene(const SceneSpec& scene);

// The particles of insertion `index` of the scene (radii drawn for a diameter range, positions placed
// without overlap with `present`), deterministic for the scene's seed. Throws InputError naming the
// insertion when they cannot fit.
std::vector<ParticleSpec> insertion_particles(const SceneSpec& scene, int index, const HostSnapshot& present);

// The time-step rule of chapter 3.2.1 over the classes of a scene (smallest diameter of each class).
double class_time_step_rule(const SceneSpec& scene, const MaterialTable& materials);

}  // namespace sievelab
