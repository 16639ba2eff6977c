#pragma once
// A scene as read from a TOML file (core/scene/scene_file.cpp), validated, before anything is built from it.
// SI units throughout (m, kg, s, Pa). Every named part (material, pair, class, wall, insertion, sink) is a
// TOML table keyed by its name, so that an including file or a `--set key.path=value` override can change
// one value of one part (parameter sweeps do that). `where` records the file, line and key a part came
// from, so that errors found later (the particles do not fit the region) can still point at the input.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sievelab {

struct SourceRef {
  std::string file;  // the file the value was read from (an included file, or "--set" for overrides)
  int line = 0;      // 1-based; 0 when unknown
  std::string key;   // dotted key path, e.g. "classes.bed.diameter"
  std::string str() const;  // "file:line: key"
};

struct MaterialSpec {
  std::string name;
  double density = 0;         // kg/m³
  double youngs_modulus = 0;  // Pa
  double poisson = 0;         // (−1, 0.5)
  SourceRef where;
};

// A contact law between two materials (Eq. 3.3 "tsuji": dimensionless gamma_n; Eq. 4.3 "viscous": gamma_n
// in s). A pair with a == b is the law of a material with itself. Pairs not given use [contact.default].
struct PairSpec {
  std::string name;
  std::string a, b;  // material names
  std::string damping = "tsuji";  // "tsuji" | "viscous"
  double gamma_n = 0, mu_s = 0, mu_r = 0;
  SourceRef where;
};

struct ClassSpec {
  std::string name;
  int id = 0;  // class_id on every particle of the class: classes sorted by name, 0, 1, ...
  std::string material;
  double diameter_min = 0, diameter_max = 0;  // equal for one diameter; uniform in [min, max] otherwise
  int count = 0;  // particles of the class placed by the insertions; 0 for a class that only feeders bring
  SourceRef where;
};

// Where particles are generated: an axis-aligned box, or a vertical cylinder (axis along z). Particles
// lie wholly inside the region (centres at least r from its faces), except along a periodic axis that
// the region spans from end to end of the domain. The vertical bounds are always z_lo and z_hi; with
// `above_top` they are measured from the top of the particles present at insertion time (the highest
// z + r, or the domain's lo z when there are none): how "generated on top of the packed bed" is written.
struct RegionSpec {
  std::string shape = "box";  // "box" | "cylinder"
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  // box
  double cx = 0, cy = 0, radius = 0;              // cylinder
  double z_lo = 0, z_hi = 0;
  bool above_top = false;
  SourceRef where;
};

// Random non-overlapping generation of `count` particles of a class in a region at time `time`.
struct InsertSpec {
  std::string name;
  std::string class_name;
  int count = 0;  // 0: the class's count
  double time = 0;
  RegionSpec region;
  std::array<double, 3> velocity{0, 0, 0};
  SourceRef where;
};

// Sinusoidal motion A·sin(2πf(t − start)) along a unit axis (z = A sin(2πft) for the vibrated beds).
struct VibrationSpec {
  double amplitude = 0, frequency = 0, start = 0;
  std::array<double, 3> axis{0, 0, 1};
};

struct WallSpec {
  std::string name;
  std::string type;  // "plane" | "rectangle" | "cylinder"
  std::string material;
  std::vector<std::string> classes;  // the classes it touches; empty: all (a bottom that only the bed feels)
  // plane: point and normal (particles on the + side)
  std::array<double, 3> point{0, 0, 0}, normal{0, 0, 1};
  // rectangle: centre, in-plane unit axes u and w, half-lengths; the normal is u × w
  std::array<double, 3> centre{0, 0, 0}, u{1, 0, 0}, w{0, 1, 0};
  double half_u = 0, half_w = 0;
  // cylinder (inside): a point on the axis, the axis, the radius, and the extent along the axis from the point
  std::array<double, 3> axis_point{0, 0, 0}, axis{0, 0, 1};
  double radius = 0;
  double axial_min = -1e300, axial_max = 1e300;
  VibrationSpec vibration;
  std::string moves_with;  // a deck name: the wall vibrates with that deck (the back plate of a screen)
  SourceRef where;
};

// Removes particles whose coordinate along `axis` falls below `below` (or rises above `above`); removed
// particles are recorded (time, position, class) in the run's outputs. With `deck`, the coordinate is
// that deck's a, s or h ("x", "y", "z"): below = -0.02 on "z" is 20 mm under its top face.
struct SinkSpec {
  std::string name;
  int axis = 2;  // 0, 1, 2 for "x", "y", "z"
  double below = -1e300, above = 1e300;
  std::vector<std::string> classes;  // empty: all
  std::string deck;  // non-empty: axis and bounds in this deck's frame (x, y, z = a, s, h) at rest
  SourceRef where;
};

// A perforated screen deck (core/screen/deck_geometry.hpp for its frame and aperture layout). Decks form
// layers: the decks of one layer follow each other along the material's path (`order` 1, 2, ...: a banana
// screen's two inclinations, or the two separately vibrated decks of a varied-vibration screen), and each
// deck is divided into `segments` of equal length, numbered along the layer.
struct DeckVibrationSpec {
  // Along the deck (e_s) and normal to it (e_n), at one frequency: A_s·sin(2πf(t − start)) along e_s plus
  // A_n·sin(2πf(t − start) + phase) along e_n. The thesis (Table 4-2: "sinusoidal, both along y and z")
  // gives one amplitude, so both components default to `amplitude`, in phase.
  double amplitude_along = 0, amplitude_normal = 0;
  double phase = 0;  // rad (scene files give phase_deg)
  double frequency = 0, start = 0;
};

struct DeckSpec {
  std::string name;
  std::string material;
  std::string layer = "top";
  int order = 1;
  int segments = 4;
  std::array<double, 3> origin{0, 0, 0};  // top face at the feed end, a = 0
  double inclination = 0;                 // rad (scene files give inclination_deg)
  double length = 0, thickness = 0;
  std::array<double, 2> aperture{0, 0};   // across (x), along the deck
  double bar = 0;
  DeckVibrationSpec vibration;
  SourceRef where;
};

// A feeder: particles of each class at a rate (particles per second), inserted without overlap in a
// region every `interval` seconds from `start` to `stop` (Table 4-5 feeds).
struct FeedRate {
  std::string class_name;
  double rate = 0;  // 1/s
};
struct FeedSpec {
  std::string name;
  std::vector<FeedRate> rates;  // sorted by class name
  RegionSpec region;
  std::array<double, 3> velocity{0, 0, 0};
  double start = 0, stop = 1e300, interval = 0.01;
  SourceRef where;
};

// The screen observer (chapters 4–6): per-segment flows I, O, P (Eq. 4.6, 4.7; Eq. 5.7–5.10 for a
// second layer), hold-up, partition curve, steady/choked judgement over a window at the end of the run.
struct ScreenSpec {
  bool enabled = false;
  std::vector<std::string> layers;  // top to bottom; the layers of the decks
  double window = 0;                // s at the end of the run the averages are taken over; 0: a third of it
  double tolerance = 0.1;           // steady: |feed − (underflow + overflow)| <= tolerance·feed + 3 Poisson σ
  double choke_fraction = 0.05;     // choked: hold-up growing by more than this fraction of the feed rate
  double cut_size = 0;              // m, for the efficiencies of Eq. 2.1–2.5; 0: the top layer's smallest aperture
  SourceRef where;
};

struct OutputSpec {
  double snapshot_interval = 0;  // s of simulated time between HDF5 snapshots; 0: first and last only
  double observer_interval = 0.01;  // s between observer samples (the thesis records every 0.01 s)
  double checkpoint_interval = 0;   // s of wall time between checkpoints; 0: only on Ctrl-C and at the end
  bool snapshots = true;            // false: no HDF5 snapshots at all
};

// The percolation observer (chapter 3): percolating particles are those of `percolating_class`, the bed
// is `bed_class`. The bed top is measured when the percolating particles are inserted; a particle's
// v_p,i is the bed depth it crossed over the time it took (Eq. 3.6); Er is fitted at `er_delta_t` (Eq. 3.7).
struct PercolationSpec {
  bool enabled = false;
  std::string bed_class, percolating_class;
  double er_delta_t = 1.89;  // s (chapter 3.4.2)
  double bed_bottom = 0;     // z (m) where a particle has passed the bed (the sink sits below it)
  SourceRef where;
};

// Segregation of a binary mixture (Brazil-nut runs, chapter 3.3.2): index from the mean heights of the
// large and small classes at the end.
struct SegregationSpec {
  bool enabled = false;
  std::string large_class, small_class;
  SourceRef where;
};

struct SceneSpec {
  std::string name;         // [scene] name
  std::string description;  // [scene] description
  std::string file;         // the top-level file it was loaded from
  double duration = 0;      // s
  double dt = 0;            // s; 0: the rule 0.1·sqrt(m/k) (chapter 3.2.1)
  bool force_dt = false;
  double skin = 0;  // m; 0: default
  std::uint64_t seed = 1;
  std::array<double, 3> gravity{0, 0, -9.81};
  bool lock_rotation = false;
  double rebuild_join = -1;  // SimOptions::rebuild_join; −1: the backend's default
  int reductions_as_for = -1;  // SimOptions::reductions_as_for; −1 (absent): the backend's choice
  bool mixed_precision = false;  // scene.precision = "mixed": SimOptions::precision = Precision::Mixed
  double max_overlap = 0.2;  // stop the run when an overlap exceeds this fraction of the smaller diameter

  // [domain]: the simulation box and its periodic axes
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};

  std::vector<MaterialSpec> materials;  // sorted by name
  std::vector<PairSpec> pairs;
  PairSpec default_pair;  // [contact.default]
  std::vector<ClassSpec> classes;  // sorted by name; id = index
  std::vector<InsertSpec> inserts;  // sorted by (time, name)
  std::vector<WallSpec> walls;      // sorted by name
  std::vector<SinkSpec> sinks;      // sorted by name
  std::vector<DeckSpec> decks;      // sorted by name
  std::vector<FeedSpec> feeds;      // sorted by name
  OutputSpec outputs;
  PercolationSpec percolation;
  SegregationSpec segregation;
  ScreenSpec screen;

  // The whole scene after includes and overrides, as JSON (summary.json echoes it as "parameters").
  std::string resolved_json;

  int class_index(const std::string& name) const;     // −1 when unknown
  int material_index(const std::string& name) const;  // −1 when unknown
};

}  // namespace sievelab
