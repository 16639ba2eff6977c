#pragma once
// The time loop of a spherical DEM system on Kokkos: state as Views (structure of arrays), half Verlet
// list with skin, contact kernels, velocity Verlet, stability monitor.
#include <cstdint>
#include <vector>

#include "core/step_profile.hpp"
#include "core/system.hpp"
#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/neighbor_list.hpp"
#include "kokkos_kernels/pair_blocks.hpp"
#include "kokkos_kernels/pair_forces.hpp"

namespace sievelab {

class ArchiveWriter;
class ArchiveReader;

// Precision of the pair-contact force arithmetic (pair_forces.hpp): Double, or Mixed (FP32 force law and
// history update, FP64 positions, overlaps and sums; issue 9 §2). Walls and the integrator are FP64 in both.
enum class Precision : int { Double = 0, Mixed = 1 };

struct SimOptions {
  double dt = 0;             // 0: the rule dt = 0.1·sqrt(m/k) (chapter 3.2.1)
  bool force_dt = false;     // accept dt above 3× the rule
  double skin = 0;           // 0: 0.1 × the largest diameter
  bool lock_rotation = false;
  double max_overlap_ratio = 0.2;  // stop when an overlap exceeds this fraction of the smaller diameter
  bool warn = true;          // print warnings (dt above the rule) to stderr
  // Systems whose particles come later (insertions, feeders): the largest radius that will ever be present
  // (sets the cut-off and the default skin) and the time-step rule of the particles to come.
  double r_max = 0;
  double dt_rule = 0;
  // Keep the buffers a neighbour rebuild sorts into for the next one (1), free them (0), or the backend's
  // choice (−1: kept on GPUs, where allocating synchronises the device; freed on the host).
  int keep_spare_buffers = -1;
  // Batched worlds: when some scene must be rebuilt (a particle moved more than skin/2), the scenes whose
  // largest displacement exceeds rebuild_join × skin/2 are rebuilt with it, so that many scenes share one
  // rebuild instead of each paying for its own. 1: only the scenes that must (a scene then runs bit for bit
  // as alone on Serial); −1: the backend's choice (0.5 on GPUs, where a rebuild's cost is mostly fixed
  // latency; 1 on the host, where it is proportional to the rows rebuilt).
  double rebuild_join = -1;
  // Batched worlds: a scene that fails (an overlap past max_overlap_ratio, a non-finite state) is taken out
  // of the world, its particles removed and its failure kept in retired_scenes(), and the other scenes run
  // on as they would have (they never interact with it). Off, or when every scene still running fails at
  // once, or in a world of one scene, the failure throws SimulationError as before.
  bool retire_failed_scenes = false;
  Precision precision = Precision::Double;
  // The per-step kernels whose result the host reads only against a threshold (pair and wall forces against
  // the overlap limit, the kick-drift against half the skin) run as parallel_for with rare atomics instead
  // of parallel_reduce (kokkos_kernels/reduce_to_device.hpp, MaxAboveAsFor: Kokkos 3.4's CUDA reductions
  // launch at most 256 blocks). −1: the backend's default (reduce, on GPUs too, until a GPU run has checked
  // and measured the for launch: kReductionsAsForOnGpus in simulation.cpp); 1: everywhere; 0: never. The
  // same forces and steps.
  int reductions_as_for = -1;
  // CUDA only: launch the pair kernel with Kokkos::LaunchBounds<256, pair_min_blocks> (0: none; 2 or 4),
  // capping its registers so that more blocks fit on an SM (a tuning knob for bench_settle; ignored elsewhere)
  int pair_min_blocks = 0;
  // Host backends: run the pair forces in blocks of rows that never write the same row at the same time
  // (kokkos_kernels/pair_blocks.hpp) instead of through per-thread copies of the force arrays. −1: where
  // those copies would be made (OpenMP with more than one thread) and the list gives at least 4 blocks per
  // thread and color, or else, in the finest cut, one per thread and color; 1: wherever the list gives at
  // least 2 blocks per color (also on Serial, for tests); 0: never. Ignored on GPUs (atomics there).
  int pair_blocks = -1;
  // The blocks' cut (pair_blocks.hpp): k, for blocks of span/k rows in k + 1 colors; 0: the smallest k up to
  // 4 that gives every color enough blocks (else the scatter views). A finer cut lets a list with few blocks
  // run without the per-thread force copies (their 48·threads bytes per particle). With the row kernel that
  // was slower than the copies on this 2-core VM (the settled 10k bed, OpenMP-2, k = 4: median 13.0 against
  // 16.3 M particle-steps/s, 2026-12-20); with the chunked kernel (pair_chunks) it is as fast or faster:
  // 18.1–18.7 against 16.7–17.5, with 0.6–0.8 MB less peak RSS (2026-12-21, bench_settle 10000 30000
  // blocksplit=4 against pairblocks=0, two runs each, interleaved), hence k up to 4 by default.
  int pair_block_split = 0;
  // Pair blocks on several threads: −1 one region of rows a thread, heads and tails in two launches
  // (plan_pair_regions, pair_blocks.hpp), where the list allows it and no pair_block_split is given; 0 colors
  // of blocks only; N > 0: N regions (tests: regions on one thread). The forces are the same within round-off.
  int pair_regions = -1;
  // The wall kernel visits only the rows that may touch a wall before their next rebuild (find_wall_rows,
  // walls.hpp); true: every row, as it did before (for tests and benchmarks; the forces are the same).
  bool walls_visit_every_row = false;
  // The half list's layout (kokkos_kernels/neighbor_list.hpp): 1 compressed rows, 0 padded rows, −1 the
  // backend's choice (compressed on the host, where memory per particle counts; padded on GPUs, where a
  // warp reads consecutive entries). The forces are the same either way (bit for bit on Serial).
  int compressed_list = -1;
  // Host backends: the pair forces in chunks of contacts whose force law the CPU evaluates in vector lanes
  // (kokkos_kernels/pair_forces_chunked.hpp; the same forces, bit for bit on one thread). −1 or 1: chunked
  // on the host; 0: the row kernel, one contact after the other (GPUs always run that one).
  int pair_chunks = -1;
  // Host backends: the kick-drift over blocks of rows in a vectorised loop (kokkos_kernels/integrate_chunked.hpp,
  // KickDriftChunked; the same numbers bit for bit). −1 or 1: on the host; 0: a row at a time.
  int kick_drift_chunks = -1;
};

// A scene a batched world took out (SimOptions::retire_failed_scenes): when, and the error it would have
// stopped the world with (tags in it are the world's).
struct RetiredScene {
  int scene = 0;
  long step = 0;
  double time = 0;
  std::string reason;
};

// A region that removes the particles entering it: coordinate `axis` below `below` or above `above`, for
// the classes whose bit is set in class_mask.
// With `in_deck_frame`, the coordinate is the deck's local a, s or h (core/screen/deck_geometry.hpp) of
// the deck at rest: "20 mm below the deck" or "past its discharge end" for an inclined deck.
struct Sink {
  int axis = 2;
  int scene_id = -1;  // −1: every scene of a batch
  double below = -1e300, above = 1e300;
  unsigned class_mask = ~0u;
  bool in_deck_frame = false;
  DeckGeometry deck;

  KOKKOS_INLINE_FUNCTION double coordinate(double x, double y, double z) const {
    if (!in_deck_frame) return axis == 0 ? x : (axis == 1 ? y : z);
    double a, s, h;
    deck.to_local(x - deck.origin[0], y - deck.origin[1], z - deck.origin[2], a, s, h);
    return axis == 0 ? a : (axis == 1 ? s : h);
  }
};

// A particle taken out by a sink, as it was when removed.
struct RemovedParticle {
  int tag = 0, class_id = 0, scene_id = 0, sink = 0;
  double time = 0, radius = 0;
  std::array<double, 3> x{0, 0, 0}, v{0, 0, 0};
};

// Particle state on the device. Rows are reordered by cell at every neighbour rebuild; `tag` keeps the
// index the particle had in the SystemSpec.
struct ParticleState {
  VecView x, v, w, force, torque, x_build;
  ScalarView radius, mass, inv_mass, inv_inertia;
  ScalarView w_inv_norm;  // 1/|ω| (0 for ω = 0), kept by the kick-drift kernel for ω̂ in Eq. 3.5
  IntView material, class_id, scene_id, tag;
  HistoryView wall_hist;  // (particle, wall slot)
};

// The rows a neighbour rebuild sorts: every per-particle view but force and torque (zero at a step's
// rebuild; the rare other cases are sorted apart). f(a.view, b.view) for each; callable in kernels.
template <class S, class F>
KOKKOS_INLINE_FUNCTION void for_each_sorted_field(S& a, S& b, const F& f) {
  f(a.x, b.x), f(a.x_build, b.x_build), f(a.v, b.v), f(a.w, b.w);
  f(a.radius, b.radius), f(a.mass, b.mass), f(a.inv_mass, b.inv_mass), f(a.inv_inertia, b.inv_inertia);
  f(a.w_inv_norm, b.w_inv_norm), f(a.material, b.material), f(a.class_id, b.class_id);
  f(a.scene_id, b.scene_id), f(a.tag, b.tag), f(a.wall_hist, b.wall_hist);
}

// A host copy of the state, ordered by tag (the order particles were added; tags of removed particles are
// not reused, so after a removal index and tag differ: `tag` holds them).
struct HostSnapshot {
  std::vector<std::array<double, 3>> x, v, w, force, torque;
  std::vector<double> radius, mass;
  std::vector<int> class_id, scene_id, tag;
  std::size_t size() const { return x.size(); }
};

// The time-step rule of chapter 3.2.1: dt = 0.1·sqrt(m/k), k = Hertz secant stiffness K·sqrt(δ) at overlap
// δ = 0.1·d for two particles of the class, minimum over classes (material, radius).
double time_step_rule(const SystemSpec& spec);

class Simulation {
 public:
  Simulation(const SystemSpec& spec, const SimOptions& options = {});
  Simulation(SystemSpec&& spec, const SimOptions& options = {});  // no copy of the particles kept meanwhile

  void step(long n = 1);
  // Adds particles (validated like SystemSpec::add_particle); their tags continue after the last one given.
  // Returns the first new tag. Their radius must not exceed the cut-off radius set at construction.
  int add_particles(const std::vector<ParticleSpec>& particles);
  // Removes the particles inside any sink and returns them (ordered by tag); sink = index into `sinks`.
  std::vector<RemovedParticle> apply_sinks(const std::vector<Sink>& sinks);
  // Rebuilds the neighbour list of every scene. A step rebuilds by itself, only the scenes of which some
  // particle moved more than skin/2 (others keep their rows' order and their list: a batched scene runs as
  // it runs alone); adding or removing particles rebuilds their scenes.
  void rebuild_neighbors();
  void reset_history();      // forget every tangential displacement (particle–particle and particle–wall)
  // Recompute forces and torques from the current state without advancing the contact history (dt = 0 in
  // the ξ update of Eq. 4.4): what the last step computed, evaluated again, e.g. after a rebuild.
  void evaluate_forces();

  // Checkpoints: the complete state (particles in row order, neighbour list, contact histories, time,
  // counters). load_state expects a Simulation built from the same scene (materials, walls, options).
  void save_state(ArchiveWriter& w) const;
  void load_state(const ArchiveReader& r);

  double time() const { return time_; }
  long steps() const { return steps_; }
  double dt() const { return dt_; }
  double dt_rule() const { return dt_rule_; }
  double skin() const { return skin_; }
  int size() const { return np_; }
  // Scenes in the world: 1 + the largest scene_id of any particle or wall (kernels keep scenes apart).
  int scenes() const { return nscenes_; }
  long rebuilds() const { return rebuilds_; }
  long partial_rebuilds() const { return partial_rebuilds_; }  // of them, those of some scenes' rows only
  const std::vector<RetiredScene>& retired_scenes() const { return retired_; }  // in the order they failed
  const Box& box() const { return box_; }
  const ParticleState& state() const { return s_; }
  const NeighborList& neighbors() const { return list_; }
  // Rows per block of the current list's pair forces when they run in blocks (SimOptions::pair_blocks),
  // 0 when they go through the scatter views, −1 before the first force evaluation on this list.
  int pair_block_rows() const { return pair_blocks_planned_ ? (pair_blocks_.blocks > 0 ? pair_blocks_.block : 0) : -1; }
  int pair_block_colors() const { return pair_blocks_.colors; }  // (blocks b and b' run together if b ≡ b' mod this)
  const PairBlocks& pair_block_plan() const { return pair_blocks_; }  // (for tests)
  long force_evaluations_in_blocks() const { return block_evaluations_; }  // since construction
  // Rows the wall kernel visits for the current lists (−1 before the first force evaluation on them).
  int wall_rows() const { return wall_rows_valid_ ? nwall_rows_ : -1; }
  std::vector<int> wall_row_indices() const;  // those rows (tests check them against the contacts)
  std::size_t bytes_per_particle() const;
  // Phase timings (off unless enabled; see core/step_profile.hpp).
  StepProfile& profile() { return profile_; }
  const StepProfile& profile() const { return profile_; }

  // The neighbour list's width (padded: slots per particle; compressed: the widest row at its build) and its
  // mean and largest partner counts.
  struct ListStats {
    int capacity = 0, max_partners = 0;
    double mean_partners = 0;
  };
  ListStats list_stats() const;

  HostSnapshot snapshot() const;
  double kinetic_energy() const;   // translational + rotational
  double elastic_energy() const;   // Hertz energy of all particle–particle and particle–wall contacts
  std::vector<int> permutation_tags() const;  // tag of each row (tests use it to see a re-sort)
  int next_tag() const { return next_tag_; }
  // Contacts (overlap > 0) of each particle, ordered by tag: particle–particle and particle–wall.
  void contact_counts(std::vector<int>& particle_contacts, std::vector<int>& wall_contacts) const;
  // Set the velocity of one particle (by tag) — for tests that launch particles.
  void set_velocity(int tag, std::array<double, 3> v);
  // Takes scene `scene` out of a batched world now (SimOptions::retire_failed_scenes), as a scene that blew
  // up is: its particles go and the reason is kept in retired_scenes(). Throws SimulationError with the
  // reason where it cannot (no retiring, or no other scene would run on).
  void retire_scene(int scene, const std::string& reason);

 private:
  void upload(const SystemSpec& spec);
  // Rebuilds the scenes s with rebuild[s] != 0 (dropping the rows flagged in `drop`, all of such scenes).
  // forces_zero: a step's kick-drift has just cleared the forces, so they need no sorting.
  void rebuild_scenes(const IntView& drop, int ndrop, const std::vector<int>& rebuild, bool forces_zero = false);
  // nscenes_, the per-scene wall lists and flags, after particles or walls changed; `top` is the largest
  // scene id of any particle when the caller knows it (−1: a reduction over every row finds it).
  void update_scenes(int top = -1);
  // Rebuilds the flagged scenes within their own row ranges (core/simulation_partial_rebuild.cpp); false
  // (nothing changed that matters) where it cannot: the full rebuild then runs.
  bool rebuild_partial(const std::vector<int>& rebuild);
  void record_scene_rows(const CellGrid& grid, const View<const SortIndex*>& cell_start);
  void set_particle_rows(const std::vector<ParticleSpec>& particles, int first_row, int first_tag);
  std::vector<int> rows_by_tag() const;
  void compute_forces(double history_dt);
  void update_wall_rows();  // wall_rows_ for the current build positions, if not valid
  // The failing scenes' errors: each scene whose contacts exceeded the overlap limit in the last force
  // evaluation (the kernels' per-scene ratio), or that holds a non-finite state.
  std::vector<RetiredScene> overlap_failures(long step) const;
  std::vector<RetiredScene> nonfinite_failures() const;
  void fail_scenes(std::vector<RetiredScene> failures);  // retires them, or throws the first
  bool reductions_as_for() const;  // SimOptions::reductions_as_for on this backend
  void zero_flags();  // flags_ = 0 on the device (before the force kernels, when reductions_as_for())
  void check_ratios();  // the overlap limit, against the ratios in flags_host_
  void check_forces();  // reads the ratios back and checks them, if the last forces are unchecked
  DeviceScalar flag_scalar(int k) const;  // flags_.ratio[k] as a device scalar (a reduction's result)
  void bind_scatter();  // (re)makes the scatter views when the force arrays changed
  bool use_pair_blocks();  // whether this step's pair forces run in blocks (plans them for a new list)

  SystemSpec spec_;
  SimOptions opt_;
  Box box_;
  int np_ = 0;
  int nwalls_ = 0;
  int wall_slots_ = 0;  // columns of wall_hist: the shared walls' slots, then the most of any one scene
  int nscenes_ = 1;
  double dt_ = 0, dt_rule_ = 0, skin_ = 0, time_ = 0;
  long steps_ = 0, rebuilds_ = 0, partial_rebuilds_ = 0;
  int next_tag_ = 0;
  bool friction_ = false, rolling_ = false, moving_ = false;
  bool keep_spares_ = false;
  double r_max_ = 0;
  ParticleState s_;
  ParticleState spare_;     // the rows before the last sort: the next rebuild sorts into them
  NeighborList list_;
  NeighborList spare_list_;  // the list before the last rebuild: the next rebuild builds into it
  NeighborList sub_list_;    // a partial rebuild's lists, built aside
  std::vector<int> scene_row0_;  // first row of each scene, then np (empty: scenes' rows not contiguous)
  View<PairCoeffs**> coeffs_;
  View<Wall*> walls_;
  View<WallMotion*> motion_;
  SceneWalls scene_walls_;
  IntView moved_;  // per scene: some particle moved more than rebuild_join × skin/2 since its build
  ScalarView scene_ratio_;  // per scene: the largest overlap ratio past the limit the force kernels saw (else 0)
  double rebuild_join_ = 1;
  ScatterVec force_scatter_, torque_scatter_;  // made only when the pair forces go through them
  bool uniform_coeffs_ = false;  // every material pair has the same coefficients (PairForceData)
  bool pair_blocks_planned_ = false;  // pair_blocks_ is for the current list (reset by rebuilds and loads)
  PairBlocks pair_blocks_;
  long block_evaluations_ = 0;
  IntView wall_rows_;  // the rows that may touch a wall (find_wall_rows), the first nwall_rows_ entries
  int nwall_rows_ = 0;
  bool wall_rows_valid_ = false;  // for the current lists (reset with pair_blocks_planned_)
  const double* scatter_bound_to_ = nullptr;  // s_.force.data() and rows the scatter views were made for
  std::size_t scatter_rows_ = 0;
  StepProfile profile_;
  View<StepFlags> flags_;
  View<StepFlags>::HostMirror flags_host_;
  long forces_step_ = 0;          // the step whose forces the ratios in flags_ are from
  bool forces_unchecked_ = false;  // those ratios are not checked yet
  std::vector<RetiredScene> retired_;
};

}  // namespace sievelab
