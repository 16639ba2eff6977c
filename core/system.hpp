#pragma once
// The host-side description of a system before it is uploaded: box, materials, particles, walls.
// Everything is validated when added, so a bad value is reported where it entered.
#include <array>
#include <string>
#include <vector>

#include "core/materials.hpp"
#include "kokkos_kernels/box.hpp"
#include "kokkos_kernels/walls.hpp"

namespace sievelab {

struct ParticleSpec {
  std::array<double, 3> x{0, 0, 0};
  std::array<double, 3> v{0, 0, 0};
  std::array<double, 3> w{0, 0, 0};
  double radius = 0;
  int material = 0;
  int class_id = 0;
  int scene_id = 0;
};

// Particle classes are bits of a wall's or sink's class mask.
constexpr int kMaxClasses = 32;

// Throws InputError (prefixed with `who`) for a radius <= 0, an unknown material, a class outside
// [0, kMaxClasses), a negative scene or a non-finite value.
void validate_particle(const ParticleSpec& p, const MaterialTable& materials, const std::string& who);

struct SystemSpec {
  Box box;
  MaterialTable materials;
  std::vector<ParticleSpec> particles;
  std::vector<Wall> walls;
  std::array<double, 3> gravity{0, 0, -9.81};

  // Validating adders (throw InputError naming the value).
  int add_particle(const ParticleSpec& p);
  int add_wall(const Wall& w);
  void set_box(std::array<double, 3> lo, std::array<double, 3> hi, std::array<bool, 3> periodic);
};

// Convenience constructors for walls.
Wall plane_wall(std::array<double, 3> point, std::array<double, 3> normal, int material);
Wall rectangle_wall(std::array<double, 3> centre, std::array<double, 3> u, double half_u,
                    std::array<double, 3> w, double half_w, int material);
Wall cylinder_inside_wall(std::array<double, 3> axis_point, std::array<double, 3> axis, double radius,
                          int material);
// The perforated deck of `g` (kokkos_kernels/walls.hpp: five contact slots).
Wall deck_wall(const DeckGeometry& g, int material);
// Sinusoidal vibration A·sin(2πf(t − t0)) along `dir`.
void set_vibration(Wall& wall, double amplitude, double frequency, std::array<double, 3> dir, double start_time);
// A second component at the same frequency: A2·sin(2πf(t − t0) + phase) along `dir2` (a deck along its
// length and its normal, chapter 4.2.1.2).
void set_second_vibration(Wall& wall, double amplitude, std::array<double, 3> dir, double phase);

}  // namespace sievelab
