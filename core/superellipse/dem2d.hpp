#pragma once
// A 2D DEM of superellipses on Kokkos (thesis 7.2.2): Table 7-2 forces with the exact common-normal solver or the
// Fourier tables (one shape, or a binary mixture with three tables), a box of floor and side walls, gravity, and
// the sphere code's cell sort, half Verlet list, history remap and velocity-Verlet kernels in the plane z = 0.
#include <array>
#include <string>
#include <vector>

#include "kokkos_kernels/neighbor_list.hpp"
#include "kokkos_kernels/superellipse/dem2d_kernels.hpp"
#include "kokkos_kernels/superellipse/integrate2d.hpp"

namespace sievelab::superellipse {

enum class ContactMethod { exact, table };

// Node values of one pair type's table (FourierTableGrids::interleaved) and the factor on its lengths.
struct PairTable {
  int n = 0;
  std::vector<double> nodes;  // table_rows(n) * table_cols(n) * kTableComponents; empty: the exact solver
  double length_scale = 1.0;
};

struct Dem2DSetup {
  std::vector<Shape> shapes;  // 1 or 2 shapes (metres); particle shape index 0 or 1
  PairMaterial material;      // particles and walls (Table 7-3)
  double density = 2500.0;    // kg/m^3
  double thickness = 0.0;     // m: mass = density * area * thickness (the thesis gives a 3D density)
  double width = 0.0;         // box [0, width] in x, floor at y = 0, open top
  double gravity = 9.81;      // m/s^2, along -y
  double dt = 1e-5;
  double skin = 0.0;          // neighbour skin; 0: 0.2 * the largest circumscribed radius
  double max_overlap_ratio = 0.2;  // d_n / D beyond which the run stops (time step too large)
  ContactMethod method = ContactMethod::table;
  // Host backends, table method: the table contacts of all pairs in vector loops before the pair kernel
  // (table_contact_batch.hpp), instead of one at a time inside it. The same values up to round-off.
  bool vector_table_contacts = true;
  PairTable tables[kPairTypes];  // A-A, A-B (frame of A), B-B; used when method == table
};

struct Particle2D {
  double x = 0, y = 0, theta = 0;
  double vx = 0, vy = 0, omega = 0;
  int shape = 0;
  int tag = 0;  // given by the constructor: the input order
};

class SuperellipseDem2D {
 public:
  SuperellipseDem2D(const Dem2DSetup& setup, const std::vector<Particle2D>& particles);

  void step(long n);
  void evaluate_forces();  // forces and torques of the current state, history not advanced

  int size() const { return np_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  long rebuilds() const { return rebuilds_; }
  long failures() const { return failures_; }  // contacts without a valid geometry so far (exact solver)
  double max_overlap_seen() const { return max_overlap_seen_; }  // largest d_n / D so far
  bool uses_table(int pair_type) const { return models_.use_table[pair_type] != 0; }
  // Whether the table contacts run in vector loops before the pair kernel (Dem2DSetup::vector_table_contacts).
  bool stores_table_geometries() const;
  const Dem2DSetup& setup() const { return setup_; }
  double mass_of_shape(int k) const { return mass_[k]; }
  double inertia_of_shape(int k) const { return inertia_[k]; }

  // Host copies in tag order.
  std::vector<Particle2D> particles() const;
  std::vector<std::array<double, 3>> forces() const;  // fx, fy, torque_z of the last evaluation
  // Particle-particle contacts with d_n > 0, from the run's contact model or (exact_geometry) the exact solver.
  std::vector<int> contact_counts(bool exact_geometry = false) const;
  double max_speed() const;
  double kinetic_energy() const;  // translational + rotational

 private:
  void rebuild_neighbors();
  void compute_forces(double history_dt);
  void store_table_geometries();

  Dem2DSetup setup_;
  PairModels models_{};
  double mass_[kMaxShapes] = {0, 0}, inertia_[kMaxShapes] = {0, 0};
  View<double*> table_nodes_[kPairTypes];
  Box box_;
  double r_max_ = 0, skin_ = 0;
  int np_ = 0;
  double time_ = 0;
  long steps_ = 0, rebuilds_ = 0, failures_ = 0;
  double max_overlap_seen_ = 0;

  VecView x_, v_, w_, force_, torque_, x_build_;
  Frames2D frames() const { return {theta_, cos_, sin_}; }

  ScalarView theta_, cos_, sin_, mass_v_, inv_mass_, inv_inertia_, radius_;
  IntView shape_, tag_, scene_;
  View<double* [kWalls2D]> wall_hist_;
  NeighborList list_;
  ScatterVec2D force_scatter_, torque_scatter_;
  StoredGeometries stored_;  // by list entry, when stores_table_geometries()
};

}  // namespace sievelab::superellipse
