// Screen runs through the run driver on small decks (scenarios/screen/ shrunk with overrides): the
// bookkeeping of the screen observer must hold exactly, whatever the physics does.
//   - per segment and class, at every sample: I − O − P = hold-up (Eq. 4.6 with its hold-up term), and
//     the O of a segment is the I of the next (Eq. 4.7); for a second layer the same, its I including
//     what falls on it from the layer above (Eq. 5.9);
//   - per class: fed = overflow + underflow + lost + still present (the mass balance);
//   - the feeder delivers floor(rate·t) particles of each class;
//   - a screen run stopped and resumed ends as the uninterrupted run (Serial: bit for bit).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/run/scene_run.hpp"
#include "tests/common/backend.hpp"
#include "tests/run/run_test_util.hpp"

using namespace sievelab;

namespace {

const std::vector<std::string> kSmall = {
    "scene.duration=0.5",          "screen.window=0.2",          "deck.main.length=0.1",
    "domain.lo=[0.0, -0.02, -0.15]", "domain.hi=[0.026, 0.16, 0.1]", "sinks.floor.below=-0.14",
    "feed.main.rates.d1=500.0",    "feed.main.rates.d2=300.0",   "feed.main.rates.d3=200.0",
    "feed.main.rates.d4=150.0",    "feed.main.rates.d5=80.0",    "feed.main.rates.d6=55.0",
    "feed.main.rates.d7=20.0",     "output.snapshot_interval=0.25"};

SceneSpec screen_scene(const std::string& file, std::vector<std::string> extra = {}) {
  std::vector<std::string> o = kSmall;
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scene(std::string(SIEVELAB_SCENARIOS_DIR) + "/screen/" + file, o);
}

struct FlowRow {
  long I = 0, O = 0, P = 0, F = 0, holdup = 0;
};
// (time, layer, segment, class) -> counts, from screen_flows.csv
using Flows = std::map<std::tuple<std::string, std::string, int, std::string>, FlowRow>;

Flows read_flows(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Flows out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("t_s", 0) == 0) continue;
    std::istringstream s(line);
    std::string t, layer, seg, cls, i, o, p, f, h;
    std::getline(s, t, ',');
    std::getline(s, layer, ',');
    std::getline(s, seg, ',');
    std::getline(s, cls, ',');
    std::getline(s, i, ',');
    std::getline(s, o, ',');
    std::getline(s, p, ',');
    std::getline(s, f, ',');
    std::getline(s, h, ',');
    out[{t, layer, std::stoi(seg), cls}] = {std::stol(i), std::stol(o), std::stol(p), std::stol(f), std::stol(h)};
  }
  return out;
}

// Checks the segment identities on every row; returns the number of rows with particles.
int check_flow_identities(const Flows& flows) {
  int busy = 0, bad = 0;
  for (const auto& [key, r] : flows) {
    const auto& [t, layer, seg, cls] = key;
    if (r.I - r.O - r.P != r.holdup && ++bad <= 5)
      ADD_FAILURE() << "I - O - P = " << r.I - r.O - r.P << " != hold-up " << r.holdup << " at t " << t << " layer "
                    << layer << " segment " << seg << " class " << cls;
    long upstream = 0;  // O of the segment before (none before the first)
    if (seg > 1) {
      const auto prev = flows.find({t, layer, seg - 1, cls});
      if (prev == flows.end()) {
        ADD_FAILURE() << "no row for segment " << seg - 1;
        continue;
      }
      upstream = prev->second.O;
    }
    if (r.I != upstream + r.F && ++bad <= 5)
      ADD_FAILURE() << "I = " << r.I << " != O(previous) + F = " << upstream << " + " << r.F << " at t " << t << " segment " << seg;
    busy += r.holdup > 0;
  }
  EXPECT_EQ(bad, 0);
  return busy;
}

void check_mass_balance(const nlohmann::json& s, const std::vector<std::string>& layers) {
  ASSERT_TRUE(s.contains("mass_balance"));
  long fed = 0, out = 0;
  for (const auto& m : s["mass_balance"]) {
    long products = m["lost"].get<long>() + m["present"].get<long>();
    for (const auto& l : layers) products += m[l + "_overflow"].get<long>() + m[l + "_underflow"].get<long>();
    EXPECT_EQ(m["fed"].get<long>(), products) << m.dump();
    fed += m["fed"].get<long>();
    out += products - m["present"].get<long>();
  }
  EXPECT_GT(out, fed / 10) << "particles must have left the screen for the check to mean anything";
}

}  // namespace

TEST(ScreenRun, FlowsBalanceExactlyAndTheFeederKeepsItsRates) {
  const SceneSpec scene = screen_scene("single_deck_reduced.toml");
  RunOptions o;
  o.out_dir = test::scratch_dir("screen-single");
  o.progress = false;
  const RunOutcome r = run_scene(scene, o);
  ASSERT_TRUE(r.completed);
  const nlohmann::json& s = r.summary;
  const Flows flows = read_flows(o.out_dir + "/screen_flows.csv");
  EXPECT_GT(check_flow_identities(flows), 100);
  check_mass_balance(s, {"top"});
  EXPECT_EQ(s["removed_on_deck"], 0);
  // floor(rate·t) per class at the last feed event (t = duration, within one particle of rounding in t)
  const std::map<std::string, double> rates = {{"d1", 500}, {"d2", 300}, {"d3", 200}, {"d4", 150},
                                               {"d5", 80},  {"d6", 55},  {"d7", 20}};
  int c = 0;
  for (const auto& [name, rate] : rates) {
    EXPECT_NEAR(s["mass_balance"][c]["fed"].get<double>(), rate * 0.5, 1.0) << name;
    ++c;
  }
  // the keys scripts rely on (issue 4)
  for (const char* k : {"state", "classes_mm", "feed_per_s", "segments", "partition", "d25_mm", "d50_mm", "d75_mm", "ep_mm"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(s["state"] == "steady" || s["state"] == "choked" || s["state"] == "undetermined");
  ASSERT_EQ(s["segments"].size(), 4u);
  for (const auto& seg : s["segments"])
    for (const char* k : {"I", "O", "P"}) EXPECT_EQ(seg[k].size(), 7u) << k;
  EXPECT_EQ(s["classes_mm"].size(), 7u);
  EXPECT_NEAR(s["classes_mm"][0].get<double>(), 1.1, 1e-12);
  // the oversize class (3.7 mm > 3.5 mm apertures) cannot pass: it never appears in P
  for (const auto& seg : s["segments"]) EXPECT_EQ(seg["P"][6].get<double>(), 0.0);
}

TEST(ScreenRun, DoubleLayerBookkeeping) {
  const SceneSpec scene = screen_scene("double_layer.toml", {"deck.bottom.length=0.1"});
  RunOptions o;
  o.out_dir = test::scratch_dir("screen-double");
  o.progress = false;
  const RunOutcome r = run_scene(scene, o);
  ASSERT_TRUE(r.completed);
  const nlohmann::json& s = r.summary;
  const Flows flows = read_flows(o.out_dir + "/screen_flows.csv");
  check_flow_identities(flows);
  check_mass_balance(s, {"top", "bottom"});
  ASSERT_TRUE(s.contains("layers"));
  // Eq. 5.9 over the whole run: what the bottom layer received from above (its F) is what the top layer
  // passed, less what is still falling between them at the end
  long top_passed = 0, bottom_from_above = 0;
  std::string t_end = std::get<0>(flows.begin()->first);
  for (const auto& [key, row] : flows)
    if (std::stod(std::get<0>(key)) > std::stod(t_end)) t_end = std::get<0>(key);
  for (const auto& [key, row] : flows) {
    if (std::get<0>(key) != t_end) continue;
    if (std::get<1>(key) == "top") top_passed += row.P;
    if (std::get<1>(key) == "bottom") bottom_from_above += row.F;
  }
  EXPECT_GT(top_passed, 100);
  EXPECT_LE(bottom_from_above, top_passed);
  EXPECT_GE(bottom_from_above, top_passed - 60) << "at most the particles of a few samples in flight";
}

TEST(ScreenRun, ResumedScreenRunEqualsUninterruptedRun) {
  const SceneSpec scene = screen_scene("single_deck_reduced.toml", {"scene.duration=0.3", "screen.window=0.1"});
  RunOptions a;
  a.out_dir = test::scratch_dir("screen-whole");
  a.progress = false;
  const RunOutcome whole = run_scene(scene, a);
  ASSERT_TRUE(whole.completed);
  RunOptions b = a;
  b.out_dir = test::scratch_dir("screen-parts");
  b.stop_after_steps = whole.steps / 2;
  ASSERT_FALSE(run_scene(scene, b).completed);
  b.stop_after_steps = 0;
  b.resume = true;
  const RunOutcome second = run_scene(scene, b);
  ASSERT_TRUE(second.completed);
  EXPECT_EQ(whole.summary["mass_balance"], second.summary["mass_balance"]);
  if (test::is_serial()) {
    EXPECT_EQ(test::read_text(a.out_dir + "/screen_flows.csv"), test::read_text(b.out_dir + "/screen_flows.csv"));
    EXPECT_EQ(whole.summary["segments"], second.summary["segments"]);
  }
}
