// Sweep files: the design's parts and how they multiply (grid product, listed cases, LHS strata, repeats
// with seeds), stable case ids, and the errors for bad input, each naming the file, the line and the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/errors.hpp"
#include "core/sweep/cases.hpp"
#include "core/sweep/hash.hpp"
#include "core/sweep/sweep_file.hpp"
#include "sweep_test_util.hpp"

using namespace sievelab;
using namespace sievelab::sweep;

namespace {

SweepSpec parse(const std::string& body) { return parse_sweep(test::sweep_text(body), "sweep.toml", "."); }

std::string error_of(const std::string& body, bool load_scenes = false) {
  try {
    const SweepSpec s = parse(body);
    if (load_scenes) cases_with_scenes(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const Value* param(const Case& c, const std::string& key) {
  for (const Value& v : c.params)
    if (v.key == key) return &v;
  return nullptr;
}

}  // namespace

TEST(SweepFile, GridIsTheProductOfItsAxesFirstAxisSlowest) {
  const SweepSpec s = parse(
      "[grid]\n"
      "walls.floor.vibration.frequency = [5.0, 10.0, 15.0]\n"
      "\"walls.floor.vibration.amplitude\" = [0.001, 0.002]\n"
      "classes.fines.diameter = [0.0010, 0.0012, 0.0014, 0.0016]\n");
  ASSERT_EQ(s.grid.size(), 3u);
  EXPECT_EQ(s.grid[0].key, "walls.floor.vibration.frequency");  // file order, not toml++'s sorted order
  EXPECT_EQ(s.grid[1].key, "walls.floor.vibration.amplitude");
  const std::vector<Case> cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 24u);
  EXPECT_EQ(cases[0].set, (std::vector<std::string>{"walls.floor.vibration.frequency=5.0",
                                                    "walls.floor.vibration.amplitude=0.001",
                                                    "classes.fines.diameter=0.001"}));
  EXPECT_EQ(cases[1].set[2], "classes.fines.diameter=0.0012");  // the last axis varies fastest
  EXPECT_EQ(cases[4].set[1], "walls.floor.vibration.amplitude=0.002");
  EXPECT_EQ(cases[8].set[0], "walls.floor.vibration.frequency=10.0");
  std::set<std::string> points, ids;
  for (const Case& c : cases) {
    std::string p;
    for (const std::string& x : c.set) p += x + ";";
    points.insert(p);
    ids.insert(c.id);
    EXPECT_EQ(c.id.substr(0, 5), (c.index < 10 ? "000" : "00") + std::to_string(c.index) + "-");
  }
  EXPECT_EQ(points.size(), 24u);
  EXPECT_EQ(ids.size(), 24u);
}

TEST(SweepFile, ListedCasesMultiplyTheGridAndMaySetSeveralKeys) {
  const SweepSpec s = parse(
      "[grid]\n"
      "walls.floor.vibration.frequency = [10.0, 20.0]\n"
      "[[case]]\n"
      "feed = \"small\"\n"
      "classes.fines = { diameter = 0.001, count = 10 }\n"
      "[[case]]\n"
      "feed = \"large\"\n"
      "classes.fines.diameter = 0.0015\n"
      "[[case]]\n"
      "feed = \"large, mixed\"\n");
  const std::vector<Case> cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 6u);
  // a variable (no dot) is a column, never a --set; tables are flattened into dotted keys
  EXPECT_EQ(cases[0].set, (std::vector<std::string>{"walls.floor.vibration.frequency=10.0",
                                                    "classes.fines.diameter=0.001", "classes.fines.count=10"}));
  EXPECT_EQ(param(cases[0], "feed")->literal, "\"small\"");
  EXPECT_EQ(param(cases[1], "feed")->json, "large");
  EXPECT_EQ(cases[2].set, (std::vector<std::string>{"walls.floor.vibration.frequency=10.0"}));
  EXPECT_EQ(cases[5].set[0], "walls.floor.vibration.frequency=20.0");
  // a listed case that leaves a key out gets the base scene's value as its column value
  const std::vector<Case> loaded = cases_with_scenes(s);
  ASSERT_NE(param(loaded[2], "classes.fines.count"), nullptr);
  EXPECT_EQ(param(loaded[2], "classes.fines.count")->json, 20);
  EXPECT_EQ(param(loaded[2], "classes.fines.diameter")->json, 0.00117);
  EXPECT_EQ(param_columns(s), (std::vector<std::string>{"walls.floor.vibration.frequency", "feed",
                                                        "classes.fines.diameter", "classes.fines.count"}));
}

TEST(SweepFile, LhsPutsOneSampleInEveryStratumOfEveryRange) {
  const int n = 40;
  const std::string body =
      "[lhs]\nsamples = " + std::to_string(n) +
      "\nseed = 3\nlog = [\"walls.floor.vibration.frequency\"]\n"
      "[lhs.ranges]\n"
      "A_over_D = [0.01, 1.5]\n"
      "walls.floor.vibration.frequency = [1.0, 35.0]\n";
  const std::vector<Case> cases = expand_cases(parse(body));
  ASSERT_EQ(cases.size(), static_cast<std::size_t>(n));
  std::vector<int> a(n), f(n);
  for (const Case& c : cases) {
    const double ad = param(c, "A_over_D")->json, fr = param(c, "walls.floor.vibration.frequency")->json;
    ASSERT_GE(ad, 0.01);
    ASSERT_LT(ad, 1.5);
    ASSERT_GE(fr, 1.0);
    ASSERT_LT(fr, 35.0);
    ++a[static_cast<std::size_t>(std::floor((ad - 0.01) / (1.5 - 0.01) * n))];
    ++f[static_cast<std::size_t>(std::floor(std::log(fr / 1.0) / std::log(35.0) * n))];  // log strata
    EXPECT_EQ(c.set.size(), 1u);  // A_over_D is a variable
  }
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(a[k], 1) << "linear stratum " << k;
    EXPECT_EQ(f[k], 1) << "log stratum " << k;
  }
  // deterministic with its seed; another seed gives other samples
  const std::vector<Case> again = expand_cases(parse(body));
  for (int i = 0; i < n; ++i) EXPECT_EQ(again[i].set, cases[i].set);
  std::string other = body;
  other.replace(other.find("seed = 3"), 8, "seed = 4");
  EXPECT_NE(expand_cases(parse(other))[0].set, cases[0].set);
}

TEST(SweepFile, RepeatsGetConsecutiveOrListedSeeds) {
  const std::vector<Case> a = expand_cases(parse("repeats = 3\nseed = 10\n[grid]\nA = [1, 2]\n"));
  ASSERT_EQ(a.size(), 6u);
  std::vector<std::string> sets;
  for (const Case& c : a) sets.push_back(c.set.back());
  EXPECT_EQ(sets, (std::vector<std::string>{"scene.seed=10", "scene.seed=11", "scene.seed=12", "scene.seed=10",
                                            "scene.seed=11", "scene.seed=12"}));
  EXPECT_EQ(a[4].repeat, 1);
  const std::vector<Case> b = expand_cases(parse("seeds = [7, 3]\n"));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[1].set, (std::vector<std::string>{"scene.seed=3"}));
  // one repeat and no seed: the base scene's own seed, no override
  EXPECT_TRUE(expand_cases(parse("[grid]\nA = [1]\n"))[0].set.empty());
}

TEST(SweepFile, CaseIdsDependOnlyOnTheCaseParameters) {
  const std::string body = "[grid]\nwalls.floor.vibration.frequency = [10.0, 20.0]\n";
  const std::vector<Case> a = expand_cases(parse(body)), b = expand_cases(parse("# a comment\n" + body));
  EXPECT_EQ(a[0].id, b[0].id);
  EXPECT_EQ(a[1].id, b[1].id);
  std::string changed = body;
  changed.replace(changed.find("20.0"), 4, "25.0");
  const std::vector<Case> c = expand_cases(parse(changed));
  EXPECT_EQ(c[0].id, a[0].id);
  EXPECT_NE(c[1].id, a[1].id);
  EXPECT_EQ(c[1].id.substr(0, 5), "0001-");
}

TEST(SweepFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("[gird]\nA = [1]\n"),
            "sweep.toml:5: gird: unknown key; allowed here: case, derived, fixed, grid, lhs, sweep");
  EXPECT_EQ(error_of("repeat = 2\n"),
            "sweep.toml:5: sweep.repeat: unknown key; allowed here: base, description, name, repeats, seed, seeds");
  EXPECT_EQ(error_of("[lhs]\nsamples = 4\nrange = { A = [0, 1] }\n"),
            "sweep.toml:7: lhs.range: unknown key; allowed here: log, ranges, samples, seed");
  EXPECT_EQ(error_of("[lhs]\nsamples = 4\nranges = { A = [2.0, 1.0] }\n"),
            "sweep.toml:7: lhs.ranges.A: expected [min, max] with max > min (got [2, 1])");
  EXPECT_EQ(error_of("[lhs]\nsamples = 4\nranges = { A = [0.5] }\n"),
            "sweep.toml:7: lhs.ranges.A: expected an array of 2 numbers, got 1 value");
  EXPECT_EQ(error_of("[lhs]\nsamples = 0\nranges = { A = [0, 1] }\n"), "sweep.toml:6: lhs.samples: must be > 0 (got 0)");
  EXPECT_EQ(error_of("[lhs]\nsamples = 4\nranges = { A = [0.0, 1.0] }\nlog = [\"A\"]\n"),
            "sweep.toml:8: lhs.log[0]: a log-scale range needs lo > 0 (sweep.toml:7: lhs.ranges.A starts at 0)");
  EXPECT_EQ(error_of("[lhs]\nsamples = 4\nranges = { A = [0.1, 1.0] }\nlog = [\"B\"]\n"),
            "sweep.toml:8: lhs.log[0]: \"B\" is not a key of lhs.ranges");
  EXPECT_EQ(error_of("[grid]\nA = [1, 2]\n[lhs]\nsamples = 2\nranges = { A = [0, 1] }\n"),
            "sweep.toml:9: lhs.ranges.A: already set by [grid] (sweep.toml:6: grid.A); a key may be given by one "
            "part of the sweep only");
  EXPECT_EQ(error_of("[grid]\nA = []\n"), "sweep.toml:6: grid.A: a grid axis needs at least one value");
  EXPECT_EQ(error_of("[grid]\nA = 1\n"), "sweep.toml:6: grid.A: expected an array of the values the axis takes, got an integer");
  EXPECT_EQ(error_of("[grid]\n\"a b.c\" = [1]\n"),
            "sweep.toml:6: grid.a b.c: expected a dotted scene key of letters, digits, '_' and '-'");
  EXPECT_EQ(error_of("seeds = [1, 2]\n[grid]\nscene.seed = [3]\n"),
            "sweep.toml:7: grid.scene.seed: scene.seed is set per repeat by [sweep] seed/seeds/repeats; give it in "
            "one place only");
  EXPECT_EQ(error_of("[derived]\n\"walls.floor.vibration.amplitude\" = \"A * 2\"\n"),
            "sweep.toml:6: derived.walls.floor.vibration.amplitude: unknown variable A (variables are the names "
            "without a dot given in [fixed], [grid], [[case]] or [lhs])");
  EXPECT_EQ(error_of("[grid]\nA = [1]\n[derived]\n\"walls.floor.vibration.amplitude\" = \"A *\"\n"),
            "sweep.toml:8: derived.walls.floor.vibration.amplitude: bad expression: expected a number, a name or '(' "
            "at character 4 of \"A *\"");
  EXPECT_EQ(error_of("[grid]\nA = [1\n"), "sweep.toml:6: TOML syntax error: Error while parsing array: encountered end-of-file");
  const std::string missing =
      test::error_message_of([] { parse_sweep("[sweep]\nbase = \"nowhere.toml\"\n", "s.toml", "/tmp"); });
  EXPECT_EQ(missing, "s.toml:2: sweep.base: no scene file at /tmp/nowhere.toml");
  EXPECT_EQ(test::error_message_of([] { parse_sweep("[sweep]\nname = \"x\"\n", "s.toml", "/tmp"); }),
            "s.toml:1: sweep.base: required key missing from [sweep]");
}

TEST(SweepFile, AKeyTheSceneDoesNotKnowIsAnErrorAtItsLine) {
  // the scene reader rejects it; the message points at the sweep file's line, names the case and says why
  EXPECT_EQ(error_of("[grid]\nwalls.floor.vibration.amplitud = [0.001, 0.002]\n", true),
            "sweep.toml:6: grid.walls.floor.vibration.amplitud[0]: case 0000-" +
                expand_cases(parse("[grid]\nwalls.floor.vibration.amplitud = [0.001, 0.002]\n"))[0].id.substr(5) +
                " (walls.floor.vibration.amplitud=0.001): the scene rejects it: unknown key; allowed here: amplitude, "
                "axis, frequency, start");
  // a misspelt part name makes a new, incomplete part: reported at the sweep key that made it
  const std::string wall = error_of("[grid]\nwalls.flor.vibration.amplitude = [0.001]\n", true);
  EXPECT_NE(wall.find("sweep.toml:6: grid.walls.flor.vibration.amplitude[0]: case 0000-"), std::string::npos) << wall;
  EXPECT_NE(wall.find("the scene rejects it: walls.flor.type: required key missing"), std::string::npos) << wall;
  // a value the scene rejects
  const std::string neg = error_of("[[case]]\nclasses.bed.diameter = -0.01\n", true);
  EXPECT_NE(neg.find("sweep.toml:6: case[0].classes.bed.diameter: case 0000-"), std::string::npos) << neg;
  EXPECT_NE(neg.find("the scene rejects it: must be > 0 (got -0.01)"), std::string::npos) << neg;
}

TEST(SweepFile, DerivedKeysAreComputedFromVariablesAndTheScene) {
  const SweepSpec s = parse(
      "[grid]\nA_over_D = [0.05, 0.1]\nd_over_D = [0.1]\n"
      "[derived]\n"
      "walls.floor.vibration.amplitude = \"A_over_D * classes.bed.diameter\"\n"
      "classes.fines.diameter = \"d_over_D * classes.bed.diameter\"\n");
  const std::vector<Case> cases = cases_with_scenes(s);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(param(cases[1], "walls.floor.vibration.amplitude")->json.get<double>(), 0.1 * 0.0117);
  EXPECT_EQ(param(cases[1], "classes.fines.diameter")->json.get<double>(), 0.1 * 0.0117);
  EXPECT_EQ(cases[0].set, (std::vector<std::string>{"walls.floor.vibration.amplitude=" + toml_float(0.05 * 0.0117),
                                                    "classes.fines.diameter=" + toml_float(0.1 * 0.0117)}));
  EXPECT_NE(cases[0].scene_hash, cases[1].scene_hash);
  // a name that is neither a variable of the case nor a number of its scene
  const std::string e = error_of("[grid]\nA = [1]\n[derived]\nwalls.floor.vibration.amplitude = \"A * classes.bed.size\"\n", true);
  EXPECT_NE(e.find("sweep.toml:8: derived.walls.floor.vibration.amplitude: case 0000-"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot evaluate \"A * classes.bed.size\": classes.bed.size is not a value of the case's scene"),
            std::string::npos)
      << e;
}

TEST(SweepFile, ValuesRoundTripThroughTomlText) {
  for (const double v : {0.1, 1.0 / 3.0, 5300.0, 1e-7, 2.5e10, -0.00117})
    EXPECT_EQ(std::stod(toml_float(v)), v) << toml_float(v);
  EXPECT_EQ(toml_float(5300.0), "5300.0");  // stays a TOML float
  EXPECT_EQ(toml_string("a \"b\"\\c\n"), "\"a \\\"b\\\"\\\\c\\n\"");
}

TEST(SweepFile, AnIncludedSweepFileGivesTheDesignAndTheIncludingFileChangesIt) {
  // designs/base.toml (its scene given relative to its own folder) and variant.toml, which includes it,
  // renames the sweep and adds a [fixed] key: the design is the base's, every case gets the new key
  namespace fs = std::filesystem;
  const fs::path dir = test::scratch_dir("include");
  fs::create_directories(dir / "designs");
  fs::create_directories(dir / "scenes");
  fs::copy_file(test::tiny_scene(), dir / "scenes" / "tiny_bed.toml");
  const std::string base_text =
      "[sweep]\nname = \"base\"\nbase = \"../scenes/tiny_bed.toml\"\n"
      "[fixed]\n\"scene.duration\" = 0.4\n"
      "[grid]\n\"walls.floor.vibration.frequency\" = [5.0, 10.0, 15.0]\n";
  test::write_text((dir / "designs" / "base.toml").string(), base_text);
  test::write_text((dir / "variant.toml").string(),
                   "include = \"designs/base.toml\"\n[sweep]\nname = \"variant\"\n"
                   "[fixed]\n\"materials.glass.youngs_modulus\" = 1e9\n");
  const SweepSpec base = load_sweep((dir / "designs" / "base.toml").string());
  const SweepSpec variant = load_sweep((dir / "variant.toml").string());
  EXPECT_EQ(variant.name, "variant");
  EXPECT_EQ(fs::path(variant.base), fs::absolute(dir / "scenes" / "tiny_bed.toml").lexically_normal());
  const std::vector<Case> a = cases_with_scenes(base), b = cases_with_scenes(variant);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  ASSERT_EQ(variant.fixed.size(), 2u);  // the base's key kept, the variant's added
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].params.size(), a[i].params.size());
    const std::string key = "materials.glass.youngs_modulus=";
    const auto e = std::find_if(b[i].set.begin(), b[i].set.end(), [&](const std::string& x) { return x.rfind(key, 0) == 0; });
    ASSERT_NE(e, b[i].set.end());
    EXPECT_EQ(std::stod(e->substr(key.size())), 1e9);
    EXPECT_NE(std::find(b[i].set.begin(), b[i].set.end(), "scene.duration=0.4"), b[i].set.end());
  }
  // a file without includes keeps the hash of its text (sweep folders made before includes resume); one
  // with includes changes its hash when an included file changes
  EXPECT_EQ(base.content_hash, hex_hash(base_text));
  test::write_text((dir / "designs" / "base.toml").string(), base_text + "\"scene.seed\" = [1, 2]\n");
  EXPECT_NE(load_sweep((dir / "variant.toml").string()).content_hash, variant.content_hash);
  // an include cycle is an error naming the file and the line of the include
  test::write_text((dir / "designs" / "base.toml").string(), "include = \"../variant.toml\"\n" + base_text);
  const std::string cycle = test::error_message_of([&] { load_sweep((dir / "variant.toml").string()); });
  EXPECT_NE(cycle.find("include cycle"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("base.toml:1: include"), std::string::npos) << cycle;
}

TEST(SweepFile, TheThesisSweepFilesLoadEveryCase) {
  // scenarios/sweeps/: every case's scene loads (as --dry-run checks), in the numbers their comments give
  const std::vector<std::pair<std::string, std::size_t>> files = {{"percolation_table3_2.toml", 294},
                                                                  {"percolation_table3_2_e1e9.toml", 294},
                                                                  {"percolation_spontaneous.toml", 12},
                                                                  {"single_deck_table4_3.toml", 588},
                                                                  {"choking_table6_2.toml", 330},
                                                                  {"double_layer_top_table5_2.toml", 144},
                                                                  {"double_layer_bottom_table5_2.toml", 120},
                                                                  {"percolation_reduced_af.toml", 64},
                                                                  {"percolation_reduced_af_pool.toml", 200}};
  for (const auto& [name, n] : files) {
    const std::vector<Case> cases = cases_with_scenes(load_sweep(std::string(SIEVELAB_SWEEP_FILES) + "/" + name));
    EXPECT_EQ(cases.size(), n) << name;
  }
}
