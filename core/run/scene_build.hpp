#pragma once
// From a parsed scene (SceneSpec) to what the engine runs: the SystemSpec (box, materials and pair laws,
// walls with their vibration and class masks), the options (time step from the rule over every class,
// the largest radius), the sinks, and the particles of each insertion.
#include <cstdint>
#include <random>
#include <vector>

#include "core/scene/insertion.hpp"
#include "core/scene/scene_spec.hpp"
#include "core/simulation.hpp"

namespace sievelab {

struct BuiltScene {
  SystemSpec system;  // no particles: they come from the insertions and feeders
  SimOptions options;
  std::vector<Sink> sinks;      // in the order of SceneSpec::sinks
  std::vector<int> deck_walls;  // system.walls index of each SceneSpec::decks entry
};

BuiltScene build_scene(const SceneSpec& scene);

// The particles of insertion `index` of the scene (radii drawn for a diameter range, positions placed
// without overlap with `present`), deterministic for the scene's seed. Throws InputError naming the
// insertion when they cannot fit.
std::vector<ParticleSpec> insertion_particles(const SceneSpec& scene, int index, const HostSnapshot& present);

// Radii of n particles of a class: its diameter, or uniform in its diameter range (portable draws).
std::vector<double> draw_radii(const ClassSpec& cls, int n, std::mt19937_64& rng);

// A seed for stream `index` derived from `seed` (splitmix64), so that every insertion and every feed
// event has its own reproducible random numbers.
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index);

// The time-step rule of chapter 3.2.1 over the classes of a scene (smallest diameter of each class).
double class_time_step_rule(const SceneSpec& scene, const MaterialTable& materials);

}  // namespace sievelab
