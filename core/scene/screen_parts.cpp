// The screen parts of a scene file (see screen_parts.hpp and docs/scene-format.md).
#include "core/scene/screen_parts.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace sievelab::scene_detail {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

DeckVibrationSpec read_deck_vibration(const Table& t) {
  check_keys(t, {"amplitude", "amplitude_along", "amplitude_normal", "phase_deg", "frequency", "start"});
  DeckVibrationSpec v;
  const double a = number_or(t, "amplitude", 0, Bound::non_negative);
  v.amplitude_along = number_or(t, "amplitude_along", a, Bound::non_negative);
  v.amplitude_normal = number_or(t, "amplitude_normal", a, Bound::non_negative);
  v.phase = number_or(t, "phase_deg", 0) * kDegree;
  v.frequency = number(t, "frequency", Bound::non_negative);
  v.start = number_or(t, "start", 0, Bound::non_negative);
  return v;
}

// The across pitch must tile a periodic x axis, or the pattern would break at the seam.
void check_tiles_width(const Field& aperture, const DeckSpec& d, const SceneSpec& s) {
  if (!s.periodic[0]) return;
  const double pitch = d.aperture[0] + d.bar, width = s.hi[0] - s.lo[0];
  const double n = width / pitch;
  if (std::abs(n - std::round(n)) > 1e-6 || std::round(n) < 1)
    fail(aperture.at, "the across pitch (aperture " + show(d.aperture[0]) + " + bar " + show(d.bar) + " = " + show(pitch) +
                          " m) must divide the periodic domain width " + show(width) + " m (got " + show(n) + " pitches)");
}

}  // namespace

void read_decks(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : optional_parts(root, "deck")) {
    check_keys(t, {"material", "layer", "order", "segments", "origin", "inclination_deg", "length", "thickness",
                   "aperture", "bar", "vibration"});
    DeckSpec d;
    d.name = name;
    d.where = t.at;
    d.material = reference(required(t, "material"), names(s.materials), "material");
    d.layer = string_or(t, "layer", d.layer);
    if (d.layer.empty()) fail(field(t, "layer").at, "must not be empty");
    if (const Field o = field(t, "order"); o.node) d.order = positive_count(o);
    if (const Field n = field(t, "segments"); n.node) d.segments = positive_count(n);
    d.origin = to_numbers<3>(required(t, "origin"));
    const Field incl = field(t, "inclination_deg");
    const double deg = incl.node ? to_number(incl) : 0.0;
    if (!(deg > -60 && deg < 60)) fail(incl.at, "must be in (-60, 60) degrees (got " + show(deg) + ")");
    d.inclination = deg * kDegree;
    d.length = number(t, "length", Bound::positive);
    d.thickness = number(t, "thickness", Bound::positive);
    const Field ap = required(t, "aperture");
    d.aperture = to_numbers<2>(ap);
    if (!(d.aperture[0] > 0 && d.aperture[1] > 0)) fail(ap.at, "both sizes must be > 0");
    d.bar = number(t, "bar", Bound::positive);
    if (d.length < 2 * d.bar + d.aperture[1])
      fail(field(t, "length").at, "too short for one row of apertures with a bar at each end (needs >= " +
                                      show(2 * d.bar + d.aperture[1]) + " m)");
    check_tiles_width(ap, d, s);
    if (const Field v = field(t, "vibration"); v.node) d.vibration = read_deck_vibration(to_table(v));
    s.decks.push_back(d);
  }
}

void read_feeds(const Table& root, SceneSpec& s) {
  for (const auto& [name, t] : optional_parts(root, "feed")) {
    check_keys(t, {"rates", "region", "velocity", "start", "stop", "interval"});
    FeedSpec f;
    f.name = name;
    f.where = t.at;
    const Table rates = to_table(required(t, "rates"));
    for (auto&& [k, v] : rates.t) {
      const Field rf{&v, locate(v, child_key(rates.at, k.str()))};
      const std::string cls(k.str());
      if (s.class_index(cls) < 0) fail(rf.at, "unknown class \"" + cls + "\"; defined: " + join(names(s.classes)));
      f.rates.push_back({cls, bounded(rf, Bound::non_negative)});
    }
    if (f.rates.empty()) fail(rates.at, "give at least one class = rate (particles per second)");
    std::sort(f.rates.begin(), f.rates.end(), [](const FeedRate& a, const FeedRate& b) { return a.class_name < b.class_name; });
    f.region = read_region(to_table(required(t, "region")), s);
    if (f.region.above_top) fail(f.region.where, "a feed region cannot be above_top");
    f.velocity = numbers_or(t, "velocity", f.velocity);
    f.start = number_or(t, "start", f.start, Bound::non_negative);
    f.stop = number_or(t, "stop", f.stop, Bound::non_negative);
    if (!(f.stop > f.start)) fail(field(t, "stop").at, "must be > start (" + show(f.start) + ")");
    f.interval = number_or(t, "interval", f.interval, Bound::positive);
    s.feeds.push_back(f);
  }
}

void read_screen(const Table& root, SceneSpec& s) {
  const Field f = field(root, "screen");
  if (!f.node) {
    if (!s.decks.empty()) fail(f.at, "required when the scene has decks ([screen] with at least layers or window)");
    return;
  }
  const Table t = to_table(f);
  check_keys(t, {"layers", "window", "tolerance", "choke_fraction", "cut_size"});
  ScreenSpec& sc = s.screen;
  sc.enabled = true;
  sc.where = t.at;
  if (s.decks.empty()) fail(t.at, "a screen needs at least one [deck.<name>]");
  Keys deck_layers;
  for (const DeckSpec& d : s.decks)
    if (!contains(deck_layers, d.layer)) deck_layers.push_back(d.layer);
  if (const Field layers = field(t, "layers"); layers.node) {
    const toml::array& a = to_array(layers, "an array of layer names, top to bottom");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Field e = element(a, layers, i);
      const std::string name = to_string(e);
      if (!contains(deck_layers, name)) fail(e.at, "no deck has layer \"" + name + "\"; the decks' layers: " + join(deck_layers));
      if (contains(sc.layers, name)) fail(e.at, "layer \"" + name + "\" listed twice");
      sc.layers.push_back(name);
    }
    for (const std::string& l : deck_layers)
      if (!contains(sc.layers, l)) fail(layers.at, "layer \"" + l + "\" of the decks is missing from the list");
  } else {
    if (deck_layers.size() > 1) fail(SourceRef{t.at.file, t.at.line, child_key(t.at, "layers")},
                                     "required with several layers (" + join(deck_layers) + "): list them top to bottom");
    sc.layers = deck_layers;
  }
  // the decks of a layer: orders 1..n, once each
  for (const std::string& l : sc.layers) {
    std::map<int, const DeckSpec*> by_order;
    for (const DeckSpec& d : s.decks) {
      if (d.layer != l) continue;
      if (by_order.count(d.order))
        fail(d.where, "order " + std::to_string(d.order) + " of layer \"" + l + "\" is also given to deck \"" +
                          by_order[d.order]->name + "\"");
      by_order[d.order] = &d;
    }
    int expect = 1;
    for (const auto& [order, d] : by_order)
      if (order != expect++) fail(d->where, "the decks of layer \"" + l + "\" must have orders 1, 2, ... without gaps");
  }
  sc.window = number_or(t, "window", 0, Bound::non_negative);
  if (sc.window >= s.duration) fail(field(t, "window").at, "must be < scene.duration = " + show(s.duration));
  sc.tolerance = number_or(t, "tolerance", sc.tolerance, Bound::positive);
  sc.choke_fraction = number_or(t, "choke_fraction", sc.choke_fraction, Bound::positive);
  sc.cut_size = number_or(t, "cut_size", 0, Bound::non_negative);
}

}  // namespace sievelab::scene_detail
