// Scene files: TOML text -> merged table (includes, then --set overrides) -> validated SceneSpec.
// Every value keeps the toml++ source region it was parsed at (nodes are moved, never copied, while
// merging, and moves keep the region), so errors name the file and line a value came from.
#include "core/scene/scene_file.hpp"

#include <toml++/toml.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <tuple>

#include "core/errors.hpp"
#include "core/scene/screen_parts.hpp"
#include "core/scene/toml_fields.hpp"
#include "core/scene/toml_includes.hpp"

namespace sievelab {
namespace {

using namespace scene_detail;

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------------
// [scene], [domain]

void read_scene_table(const Table& root, SceneSpec& s) {
  const Table t = to_table(required(root, "scene"));
  check_keys(t, {"name", "description", "duration", "dt", "force_dt", "skin", "seed", "gravity", "lock_rotation",
                 "max_overlap", "rebuild_join", "precision", "reductions_as_for"});
  const Field name = required(t, "name");
  s.name = to_string(name);
  if (s.name.empty()) fail(name.at, "must not be empty");
  s.description = string_or(t, "description", "");
  s.duration = number(t, "duration", Bound::positive);
  s.dt = number_or(t, "dt", 0, Bound::non_negative);
  s.force_dt = bool_or(t, "force_dt", false);
  s.skin = number_or(t, "skin", 0, Bound::non_negative);
  if (const Field seed = field(t, "seed"); seed.node) {
    const std::int64_t v = to_integer(seed);
    if (v < 0) fail(seed.at, "must be >= 0 (got " + std::to_string(v) + ")");
    s.seed = static_cast<std::uint64_t>(v);
  }
  s.gravity = numbers_or(t, "gravity", s.gravity);
  s.lock_rotation = bool_or(t, "lock_rotation", false);
  s.max_overlap = number_or(t, "max_overlap", s.max_overlap, Bound::positive);
  if (const Field p = field(t, "precision"); p.node) s.mixed_precision = one_of(p, {"double", "mixed"}) == "mixed";
  if (const Field r = field(t, "reductions_as_for"); r.node) s.reductions_as_for = to_bool(r) ? 1 : 0;
  if (const Field j = field(t, "rebuild_join"); j.node) {
    s.rebuild_join = number(t, "rebuild_join", Bound::positive);
    if (s.rebuild_join > 1) fail(j.at, "must be in (0, 1] (got " + show(s.rebuild_join) + ")");
  }
}

void read_periodic(const Field& f, SceneSpec& s) {
  const toml::array& a = to_array(f, "an array of axis names");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Field axis = element(a, f, i);
    const int k = axis_index(axis);
    if (s.periodic[k]) fail(axis.at, "axis \"" + to_string(axis) + "\" listed twice");
    s.periodic[k] = true;
  }
}

void read_domain(const Table& root, SceneSpec& s) {
  const Table t = to_table(required(root, "domain"));
  check_keys(t, {"lo", "hi", "periodic"});
  s.lo = to_numbers<3>(required(t, "lo"));
  const Field hi = required(t, "hi");
  s.hi = to_numbers<3>(hi);
  check_above(hi, s.hi, s.lo);
  if (const Field p = field(t, "periodic"); p.node) read_periodic(p, s);
}

// ---------------------------------------------------------------------------------------------------
// [materials.*], [contact]

void read_materials(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : required_parts(root, "materials", "material")) {
    check_keys(t, {"density", "youngs_modulus", "poisson"});
    MaterialSpec m;
    m.name = name;
    m.density = number(t, "density", Bound::positive);
    m.youngs_modulus = number(t, "youngs_modulus", Bound::positive);
    const Field poisson = required(t, "poisson");
    m.poisson = to_number(poisson);
    if (!(m.poisson > -1 && m.poisson < 0.5)) fail(poisson.at, "must be in (-1, 0.5) (got " + show(m.poisson) + ")");
    m.where = t.at;
    s.materials.push_back(m);
  }
}

// The law's values; those not given come from `fallback` (gamma_n must be given when `gamma_required`).
PairSpec read_law(const Table& t, const PairSpec& fallback, bool gamma_required) {
  PairSpec p = fallback;
  if (const Field damping = field(t, "damping"); damping.node) p.damping = one_of(damping, {"tsuji", "viscous"});
  p.gamma_n = gamma_required ? number(t, "gamma_n", Bound::non_negative)
                             : number_or(t, "gamma_n", fallback.gamma_n, Bound::non_negative);
  p.mu_s = number_or(t, "mu_s", fallback.mu_s, Bound::non_negative);
  p.mu_r = number_or(t, "mu_r", fallback.mu_r, Bound::non_negative);
  p.where = t.at;
  return p;
}

void read_pair_materials(const Field& f, const SceneSpec& s, PairSpec& p) {
  const std::string expected = "an array of 2 material names";
  const toml::array& a = to_array(f, expected);
  if (a.size() != 2) fail(f.at, "expected " + expected + ", got " + values(a.size()));
  p.a = reference(element(a, f, 0), names(s.materials), "material");
  p.b = reference(element(a, f, 1), names(s.materials), "material");
  for (const PairSpec& q : s.pairs)
    if ((q.a == p.a && q.b == p.b) || (q.a == p.b && q.b == p.a))
      fail(f.at, "materials \"" + p.a + "\" and \"" + p.b + "\" already have a contact law (" + q.where.key + ")");
}

void read_contact(const Table& root, SceneSpec& s) {
  const Table t = to_table(required(root, "contact"));
  check_keys(t, {"default", "pairs"});
  const Table d = to_table(required(t, "default"));
  check_keys(d, {"damping", "gamma_n", "mu_s", "mu_r"});
  s.default_pair = read_law(d, PairSpec{}, true);
  s.default_pair.name = "default";
  for (const auto& [name, pt] : optional_parts(t, "pairs")) {
    check_keys(pt, {"materials", "damping", "gamma_n", "mu_s", "mu_r"});
    PairSpec p = read_law(pt, s.default_pair, false);
    p.name = name;
    read_pair_materials(required(pt, "materials"), s, p);
    s.pairs.push_back(p);
  }
}

// ---------------------------------------------------------------------------------------------------
// [classes.*]

// Sets diameter_min/max from diameter or diameter_range; returns the field it came from.
Field read_diameter(const Table& t, ClassSpec& c) {
  const Field d = field(t, "diameter"), r = field(t, "diameter_range");
  if (d.node && r.node) fail(r.at, "give either diameter or diameter_range, not both");
  if (!d.node && !r.node) fail(d.at, "required key missing from [" + t.at.key + "] (or give diameter_range = [min, max])");
  if (d.node) {
    c.diameter_min = c.diameter_max = bounded(d, Bound::positive);
    return d;
  }
  const std::array<double, 2> bounds = range(r, false);
  if (!(bounds[0] > 0)) fail(r.at, "min must be > 0 (got " + show(bounds[0]) + ")");
  c.diameter_min = bounds[0];
  c.diameter_max = bounds[1];
  return r;
}

void check_fits_domain(const Field& diameter, double d, const SceneSpec& s) {
  double side = s.hi[0] - s.lo[0];
  for (int i = 1; i < 3; ++i) side = std::min(side, s.hi[i] - s.lo[i]);
  if (d > side) fail(diameter.at, "diameter " + show(d) + " is larger than the smallest side of the domain (" + show(side) + ")");
}

void read_classes(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : required_parts(root, "classes", "particle class")) {
    check_keys(t, {"material", "diameter", "diameter_range", "count"});
    ClassSpec c;
    c.name = name;
    c.id = static_cast<int>(s.classes.size());
    c.material = reference(required(t, "material"), names(s.materials), "material");
    const Field diameter = read_diameter(t, c);
    check_fits_domain(diameter, c.diameter_max, s);
    if (const Field count = field(t, "count"); count.node) c.count = positive_count(count);
    c.where = t.at;
    s.classes.push_back(c);
  }
}

// ---------------------------------------------------------------------------------------------------
// [insert.*]

void read_inserts(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : optional_parts(root, "insert")) {
    check_keys(t, {"class", "count", "time", "velocity", "region"});
    InsertSpec in;
    in.name = name;
    in.class_name = reference(required(t, "class"), names(s.classes), "class");
    if (const Field count = field(t, "count"); count.node) in.count = positive_count(count);
    if (const Field time = field(t, "time"); time.node) {
      in.time = bounded(time, Bound::non_negative);
      if (!(in.time < s.duration))
        fail(time.at, "must be < scene.duration = " + show(s.duration) + " (got " + show(in.time) + ")");
    }
    in.velocity = numbers_or(t, "velocity", in.velocity);
    in.region = read_region(to_table(required(t, "region")), s);
    in.where = t.at;
    s.inserts.push_back(in);
  }
}

// Fills in omitted counts (a class's only insertion places all of it) and checks that the insertions of
// every class place exactly its count.
void complete_insert_counts(SceneSpec& s) {
  for (const ClassSpec& c : s.classes) {
    std::vector<InsertSpec*> mine;
    for (InsertSpec& in : s.inserts)
      if (in.class_name == c.name) mine.push_back(&in);
    Keys keys;
    for (const InsertSpec* in : mine) keys.push_back(in->where.key);
    if (c.count == 0 && !mine.empty())
      fail(SourceRef{c.where.file, c.where.line, c.where.key + ".count"},
           "required: class \"" + c.name + "\" is placed by " + join(keys));
    std::int64_t placed = 0;
    for (InsertSpec* in : mine) {
      if (in->count == 0 && mine.size() > 1)
        fail(SourceRef{in->where.file, in->where.line, in->where.key + ".count"},
             "required: class \"" + c.name + "\" has " + std::to_string(mine.size()) + " insertions (" + join(keys) + ")");
      if (in->count == 0) in->count = c.count;
      placed += in->count;
    }
    if (placed != c.count)
      fail(c.where, "count = " + std::to_string(c.count) + " particles, but its insertions (" +
                        (keys.empty() ? std::string("none") : join(keys)) + ") place " + std::to_string(placed));
  }
}

// Every class enters the scene somehow: a count placed by insertions, or a feeder.
void check_classes_inserted(const SceneSpec& s) {
  for (const ClassSpec& c : s.classes) {
    if (c.count > 0) continue;
    bool fed = false;
    for (const FeedSpec& f : s.feeds)
      for (const FeedRate& r : f.rates) fed = fed || r.class_name == c.name;
    if (!fed)
      fail(SourceRef{c.where.file, c.where.line, c.where.key + ".count"},
           "required: class "" + c.name + "" is neither placed by an insertion (count) nor fed by a [feed.<name>]");
  }
}

void sort_inserts(SceneSpec& s) {
  std::sort(s.inserts.begin(), s.inserts.end(), [](const InsertSpec& a, const InsertSpec& b) {
    return a.time != b.time ? a.time < b.time : a.name < b.name;
  });
}

// ---------------------------------------------------------------------------------------------------
// [walls.*], [sinks.*]

const Keys kWallCommonKeys = {"type", "material", "classes", "vibration", "moves_with"};
const std::vector<std::pair<std::string, Keys>> kWallKeys = {
    {"plane", {"point", "normal"}},
    {"rectangle", {"centre", "u", "w", "half_u", "half_w"}},
    {"cylinder", {"axis_point", "axis", "radius", "axial_range"}},
};

void check_wall_keys(const Table& t, const std::string& type) {
  Keys allowed = kWallCommonKeys, others;
  for (const auto& [kind, keys] : kWallKeys) {
    Keys& into = kind == type ? allowed : others;
    into.insert(into.end(), keys.begin(), keys.end());
  }
  check_keys(t, allowed, "a " + type + " wall", others);
}

VibrationSpec read_vibration(const Table& t) {
  check_keys(t, {"amplitude", "axis", "frequency", "start"});
  VibrationSpec v;
  v.amplitude = number_or(t, "amplitude", 0, Bound::non_negative);
  v.frequency = number_or(t, "frequency", 0, Bound::non_negative);
  v.start = number_or(t, "start", 0, Bound::non_negative);
  if (const Field axis = field(t, "axis"); axis.node) v.axis = unit_vector(axis);
  return v;
}

void read_rectangle(const Table& t, WallSpec& wall) {
  wall.centre = to_numbers<3>(required(t, "centre"));
  wall.u = unit_vector(required(t, "u"));
  const Field w = required(t, "w");
  wall.w = unit_vector(w);
  const double dot = wall.u[0] * wall.w[0] + wall.u[1] * wall.w[1] + wall.u[2] * wall.w[2];
  if (std::abs(dot) > 1e-9) fail(w.at, "must be perpendicular to u (dot(u, w) = " + show(dot) + " after normalising)");
  wall.half_u = number(t, "half_u", Bound::positive);
  wall.half_w = number(t, "half_w", Bound::positive);
}

void read_cylinder_wall(const Table& t, WallSpec& wall) {
  wall.axis_point = to_numbers<3>(required(t, "axis_point"));
  wall.axis = unit_vector(required(t, "axis"));
  wall.radius = number(t, "radius", Bound::positive);
  if (const Field r = field(t, "axial_range"); r.node) {
    const std::array<double, 2> bounds = range(r, true);
    wall.axial_min = bounds[0];
    wall.axial_max = bounds[1];
  }
}

void read_walls(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : optional_parts(root, "walls")) {
    WallSpec wall;
    wall.name = name;
    wall.where = t.at;
    wall.type = one_of(required(t, "type"), {"plane", "rectangle", "cylinder"});
    check_wall_keys(t, wall.type);
    wall.material = reference(required(t, "material"), names(s.materials), "material");
    if (const Field classes = field(t, "classes"); classes.node) wall.classes = references(classes, names(s.classes), "class");
    if (wall.type == "plane") {
      wall.point = to_numbers<3>(required(t, "point"));
      wall.normal = unit_vector(required(t, "normal"));
    } else if (wall.type == "rectangle") {
      read_rectangle(t, wall);
    } else {
      read_cylinder_wall(t, wall);
    }
    if (const Field v = field(t, "vibration"); v.node) wall.vibration = read_vibration(to_table(v));
    if (const Field m = field(t, "moves_with"); m.node) {
      if (t.t.contains("vibration")) fail(m.at, "give vibration or moves_with, not both");
      wall.moves_with = to_string(m);  // checked with the decks
    }
    s.walls.push_back(wall);
  }
}

void read_sinks(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : optional_parts(root, "sinks")) {
    check_keys(t, {"axis", "below", "above", "classes", "deck"});
    SinkSpec sink;
    sink.name = name;
    sink.where = t.at;
    if (const Field axis = field(t, "axis"); axis.node) sink.axis = axis_index(axis);
    if (!t.t.contains("below") && !t.t.contains("above")) fail(t.at, "give below, above or both");
    sink.below = number_or(t, "below", sink.below);
    sink.above = number_or(t, "above", sink.above);
    if (const Field classes = field(t, "classes"); classes.node) sink.classes = references(classes, names(s.classes), "class");
    if (const Field deck = field(t, "deck"); deck.node) sink.deck = to_string(deck);  // checked with the decks
    s.sinks.push_back(sink);
  }
}

// ---------------------------------------------------------------------------------------------------
// [output], [percolation], [segregation]

void read_output(const Table& root, SceneSpec& s) {
  const Field f = field(root, "output");
  if (!f.node) return;
  const Table t = to_table(f);
  check_keys(t, {"snapshot_interval", "observer_interval", "checkpoint_interval", "snapshots"});
  OutputSpec& o = s.outputs;
  o.snapshot_interval = number_or(t, "snapshot_interval", o.snapshot_interval, Bound::non_negative);
  o.observer_interval = number_or(t, "observer_interval", o.observer_interval, Bound::positive);
  o.checkpoint_interval = number_or(t, "checkpoint_interval", o.checkpoint_interval, Bound::non_negative);
  o.snapshots = bool_or(t, "snapshots", o.snapshots);
}

// Two known classes under `first` and `second` that must differ.
std::pair<std::string, std::string> class_pair(const Table& t, const SceneSpec& s, std::string_view first,
                                               std::string_view second) {
  const std::string a = reference(required(t, first), names(s.classes), "class");
  const Field b_field = required(t, second);
  const std::string b = reference(b_field, names(s.classes), "class");
  if (a == b) fail(b_field.at, "must differ from " + std::string(first) + " (both \"" + a + "\")");
  return {a, b};
}

void read_percolation(const Table& root, SceneSpec& s) {
  const Field f = field(root, "percolation");
  if (!f.node) return;
  const Table t = to_table(f);
  check_keys(t, {"bed_class", "percolating_class", "er_delta_t", "bed_bottom"});
  PercolationSpec& p = s.percolation;
  p.enabled = true;
  std::tie(p.bed_class, p.percolating_class) = class_pair(t, s, "bed_class", "percolating_class");
  p.er_delta_t = number_or(t, "er_delta_t", p.er_delta_t, Bound::positive);
  p.bed_bottom = number_or(t, "bed_bottom", p.bed_bottom);
  p.where = t.at;
}

void read_segregation(const Table& root, SceneSpec& s) {
  const Field f = field(root, "segregation");
  if (!f.node) return;
  const Table t = to_table(f);
  check_keys(t, {"large_class", "small_class"});
  SegregationSpec& g = s.segregation;
  g.enabled = true;
  std::tie(g.large_class, g.small_class) = class_pair(t, s, "large_class", "small_class");
  g.where = t.at;
}

SceneSpec read_spec(const Table& root) {
  check_keys(root, {"scene", "domain", "materials", "contact", "classes", "insert", "walls", "sinks", "output",
                    "percolation", "segregation", "deck", "feed", "screen"});
  SceneSpec s;
  read_scene_table(root, s);
  read_domain(root, s);
  read_materials(root, s);
  read_contact(root, s);
  read_classes(root, s);
  read_inserts(root, s);
  complete_insert_counts(s);
  sort_inserts(s);
  read_walls(root, s);
  read_sinks(root, s);
  read_output(root, s);
  read_percolation(root, s);
  read_segregation(root, s);
  read_decks(root, s);
  read_feeds(root, s);
  read_screen(root, s);
  for (const WallSpec& w : s.walls)
    if (!w.moves_with.empty() && std::none_of(s.decks.begin(), s.decks.end(), [&](const DeckSpec& d) { return d.name == w.moves_with; }))
      fail(SourceRef{w.where.file, w.where.line, w.where.key + ".moves_with"},
           "unknown deck \"" + w.moves_with + "\"; defined: " + join(names(s.decks)));
  for (const SinkSpec& k : s.sinks)
    if (!k.deck.empty() && std::none_of(s.decks.begin(), s.decks.end(), [&](const DeckSpec& d) { return d.name == k.deck; }))
      fail(SourceRef{k.where.file, k.where.line, k.where.key + ".deck"},
           "unknown deck \"" + k.deck + "\"; defined: " + join(names(s.decks)));
  check_classes_inserted(s);
  return s;
}

// ---------------------------------------------------------------------------------------------------
// Loading: overrides (includes: toml_includes.cpp)

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// "a.b.c" into its parts, each a bare TOML key.
std::vector<std::string> split_key(const SourceRef& at) {
  std::vector<std::string> out;
  std::istringstream in(at.key);
  for (std::string part; std::getline(in, part, '.');) out.push_back(part);
  const auto bare = [](const std::string& p) {
    return !p.empty() && std::all_of(p.begin(), p.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
  };
  if (out.empty() || at.key.back() == '.' || !std::all_of(out.begin(), out.end(), bare))
    fail(at, "bad override key: expected dotted.key of letters, digits, '_' and '-'");
  return out;
}

toml::table parse_override_value(const std::string& value, const SourceRef& at) {
  try {
    toml::table doc = toml::parse("v = " + value, std::string_view(kOverrideFile));
    if (doc.size() == 1) return doc;
  } catch (const toml::parse_error& e) {
    fail(at, "cannot parse value \"" + value + "\" as TOML: " + std::string(e.description()));
  }
  fail(at, "cannot parse value \"" + value + "\" as one TOML value");
}

// "dotted.key=value": creates the missing tables on the way and replaces the value.
void apply_override(toml::table& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail(SourceRef{kOverrideFile, 0, ""}, "bad override \"" + text + "\": expected dotted.key=value");
  const SourceRef at{kOverrideFile, 0, trim(text.substr(0, eq))};
  const std::vector<std::string> path = split_key(at);
  toml::table value = parse_override_value(trim(text.substr(eq + 1)), at);
  toml::table* t = &root;
  std::string key;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    key += (i ? "." : "") + path[i];
    toml::node* n = t->get(path[i]);
    if (!n) n = &t->insert_or_assign(path[i], toml::table{}).first->second;
    if (!n->is_table()) fail(SourceRef{kOverrideFile, 0, at.key}, key + " is " + type_name(*n) + ", not a table");
    t = n->as_table();
  }
  t->insert_or_assign(path.back(), std::move(*value.get("v")));
}

// The merged table as JSON.
nlohmann::json to_json(const toml::node& n) {
  if (const auto* t = n.as_table()) {
    nlohmann::json j = nlohmann::json::object();
    for (auto&& [k, v] : *t) j[std::string(k.str())] = to_json(v);
    return j;
  }
  if (const auto* a = n.as_array()) {
    nlohmann::json j = nlohmann::json::array();
    for (const toml::node& v : *a) j.push_back(to_json(v));
    return j;
  }
  if (const auto* v = n.as_string()) return v->get();
  if (const auto* v = n.as_integer()) return v->get();
  if (const auto* v = n.as_floating_point()) return v->get();
  if (const auto* v = n.as_boolean()) return v->get();
  return nullptr;  // dates and times: no key of a valid scene holds one
}

}  // namespace

SceneSpec parse_scene(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                      const std::string& base_dir) {
  toml::table root = resolve_includes(text, name, base_dir);
  for (const std::string& o : overrides) apply_override(root, o);
  SceneSpec s = read_spec(Table{root, SourceRef{name, 0, ""}});
  s.file = name;
  s.resolved_json = to_json(root).dump(2);
  return s;
}

SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  const std::optional<std::string> text = read_file(path);
  if (!text) throw InputError(path + ": cannot open the scene file");
  return parse_scene(*text, path, overrides, fs::path(path).parent_path().string());
}

}  // namespace sievelab
