// The scene-file parser: a complete scene's values, includes and overrides, and the message of every kind
// of input error (file, line, dotted key, what was expected).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tests/common/error_message.hpp"
#include "tests/common/source_paths.hpp"
#include "core/errors.hpp"
#include "core/scene/scene_file.hpp"

namespace sievelab {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kData = SIEVELAB_SCENE_TEST_DATA;

// A small valid scene; error tests change one line of it (see with()).
const std::string kMinimal = R"([scene]
name = "t"
duration = 1.0
[domain]
lo = [0, 0, 0]
hi = [0.1, 0.1, 0.5]
[materials.glass]
density = 2500
youngs_modulus = 1e7
poisson = 0.3
[contact.default]
gamma_n = 0.3
[classes.bed]
material = "glass"
diameter = 0.01
count = 100
[insert.bed]
class = "bed"
region = { shape = "box", lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }
)";

// kMinimal with the line `line` replaced by `replacement` (which may hold several lines, or none).
std::string with(const std::string& line, const std::string& replacement) {
  const std::string text = kMinimal;
  const auto at = text.find(line + "\n");
  EXPECT_NE(at, std::string::npos) << line;
  return text.substr(0, at) + replacement + text.substr(at + line.size());
}

// "inline.toml:N", N the 1-based line of kMinimal that starts with `line`.
std::string at_line(const std::string& line) {
  const auto at = kMinimal.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  int n = 1;
  for (std::size_t i = 0; i < at; ++i) n += kMinimal[i] == '\n';
  return "inline.toml:" + std::to_string(n) + ":";
}


std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return test::error_message([&] { parse_scene(text, "inline.toml", overrides, kData); });
}

std::string load_error(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return test::error_message([&] { load_scene(kData + "/" + file, overrides); });
}

// ---------------------------------------------------------------------------------------------------
// A complete scene

class SceneValid : public ::testing::Test {
 protected:
  SceneSpec s = load_scene(kData + "/valid.toml");
};

TEST_F(SceneValid, SceneAndDomain) {
  EXPECT_EQ(s.name, "vibrated-bed");
  EXPECT_EQ(s.description, "fines percolating through a vibrated bed");
  EXPECT_EQ(s.file, kData + "/valid.toml");
  EXPECT_DOUBLE_EQ(s.duration, 3.0);  // an integer where a float is expected
  EXPECT_DOUBLE_EQ(s.dt, 1e-6);
  EXPECT_TRUE(s.force_dt);
  EXPECT_DOUBLE_EQ(s.skin, 0.001);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.gravity[2], -9.81);
  EXPECT_TRUE(s.lock_rotation);
  EXPECT_DOUBLE_EQ(s.hi[2], 0.5);
  EXPECT_TRUE(s.periodic[0]);
  EXPECT_TRUE(s.periodic[1]);
  EXPECT_FALSE(s.periodic[2]);
}

TEST_F(SceneValid, MaterialsAndClassesSortedByName) {
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "glass");
  EXPECT_EQ(s.materials[1].name, "steel");
  EXPECT_DOUBLE_EQ(s.materials[1].youngs_modulus, 2e8);
  EXPECT_DOUBLE_EQ(s.materials[1].poisson, 0.29);
  EXPECT_EQ(s.material_index("steel"), 1);
  EXPECT_EQ(s.material_index("wood"), -1);

  ASSERT_EQ(s.classes.size(), 2u);
  EXPECT_EQ(s.classes[0].name, "bed");
  EXPECT_EQ(s.classes[0].id, 0);
  EXPECT_DOUBLE_EQ(s.classes[0].diameter_min, 0.0117);
  EXPECT_DOUBLE_EQ(s.classes[0].diameter_max, 0.0117);
  EXPECT_EQ(s.classes[0].count, 5000);
  EXPECT_EQ(s.classes[1].name, "fines");
  EXPECT_EQ(s.classes[1].id, 1);
  EXPECT_DOUBLE_EQ(s.classes[1].diameter_min, 0.002);
  EXPECT_DOUBLE_EQ(s.classes[1].diameter_max, 0.003);
  EXPECT_EQ(s.class_index("fines"), 1);
  EXPECT_EQ(s.class_index("sand"), -1);
  EXPECT_EQ(s.classes[1].where.key, "classes.fines");
  EXPECT_EQ(s.classes[1].where.line, 38);
  EXPECT_EQ(s.classes[1].where.file, kData + "/valid.toml");
}

TEST_F(SceneValid, PairInheritsFromDefault) {
  EXPECT_EQ(s.default_pair.damping, "viscous");
  EXPECT_DOUBLE_EQ(s.default_pair.gamma_n, 0.3);
  ASSERT_EQ(s.pairs.size(), 1u);
  const PairSpec& p = s.pairs[0];
  EXPECT_EQ(p.name, "glass-steel");
  EXPECT_EQ(p.a, "glass");
  EXPECT_EQ(p.b, "steel");
  EXPECT_DOUBLE_EQ(p.gamma_n, 0.05);
  EXPECT_EQ(p.damping, "viscous");
  EXPECT_DOUBLE_EQ(p.mu_s, 0.3);
  EXPECT_DOUBLE_EQ(p.mu_r, 0.0001);
}

TEST_F(SceneValid, InsertsSortedByTimeWithRegions) {
  ASSERT_EQ(s.inserts.size(), 3u);
  EXPECT_EQ(s.inserts[0].name, "bed");
  EXPECT_EQ(s.inserts[0].count, 5000);  // omitted: the class's count
  EXPECT_EQ(s.inserts[1].name, "fines_early");
  EXPECT_EQ(s.inserts[2].name, "fines_late");
  EXPECT_DOUBLE_EQ(s.inserts[2].time, 1.0);

  const RegionSpec& box = s.inserts[0].region;
  EXPECT_EQ(box.shape, "box");
  EXPECT_DOUBLE_EQ(box.x_hi, 0.1);
  EXPECT_DOUBLE_EQ(box.y_hi, 0.1);
  EXPECT_DOUBLE_EQ(box.z_lo, 0.0);
  EXPECT_DOUBLE_EQ(box.z_hi, 0.6);
  EXPECT_FALSE(box.above_top);
  EXPECT_EQ(box.where.key, "insert.bed.region");

  const InsertSpec& early = s.inserts[1];
  EXPECT_EQ(early.count, 200);
  EXPECT_DOUBLE_EQ(early.velocity[2], -0.1);
  EXPECT_EQ(early.region.shape, "cylinder");  // written as a sub-table (dotted keys)
  EXPECT_DOUBLE_EQ(early.region.cx, 0.05);
  EXPECT_DOUBLE_EQ(early.region.radius, 0.04);
  EXPECT_DOUBLE_EQ(early.region.z_hi, 0.02);
  EXPECT_TRUE(early.region.above_top);
}

TEST_F(SceneValid, WallsNormalised) {
  ASSERT_EQ(s.walls.size(), 3u);
  const WallSpec& floor = s.walls[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.type, "plane");
  EXPECT_EQ(floor.material, "steel");
  EXPECT_EQ(floor.classes, std::vector<std::string>{"bed"});
  EXPECT_DOUBLE_EQ(floor.normal[2], 1.0);
  EXPECT_DOUBLE_EQ(floor.vibration.amplitude, 0.00117);
  EXPECT_DOUBLE_EQ(floor.vibration.frequency, 10.0);
  EXPECT_DOUBLE_EQ(floor.vibration.start, 0.7);
  EXPECT_DOUBLE_EQ(floor.vibration.axis[0], 0.0);
  EXPECT_DOUBLE_EQ(floor.vibration.axis[1], 0.6);
  EXPECT_DOUBLE_EQ(floor.vibration.axis[2], 0.8);

  const WallSpec& lid = s.walls[1];
  EXPECT_EQ(lid.type, "rectangle");
  EXPECT_DOUBLE_EQ(lid.u[0], 1.0);
  EXPECT_DOUBLE_EQ(lid.half_w, 0.04);
  EXPECT_TRUE(lid.classes.empty());

  const WallSpec& tube = s.walls[2];
  EXPECT_EQ(tube.type, "cylinder");
  EXPECT_DOUBLE_EQ(tube.axis[2], 1.0);
  EXPECT_DOUBLE_EQ(tube.radius, 0.045);
  EXPECT_DOUBLE_EQ(tube.axial_max, 0.5);
}

TEST_F(SceneValid, SinksOutputsObservers) {
  ASSERT_EQ(s.sinks.size(), 2u);
  EXPECT_EQ(s.sinks[0].name, "bottom");
  EXPECT_EQ(s.sinks[0].axis, 2);
  EXPECT_DOUBLE_EQ(s.sinks[0].below, -0.01);
  EXPECT_GT(s.sinks[0].above, 1e299);
  EXPECT_EQ(s.sinks[1].axis, 0);
  EXPECT_DOUBLE_EQ(s.sinks[1].above, 1.0);

  EXPECT_DOUBLE_EQ(s.outputs.snapshot_interval, 0.05);
  EXPECT_DOUBLE_EQ(s.outputs.observer_interval, 0.02);
  EXPECT_DOUBLE_EQ(s.outputs.checkpoint_interval, 600);
  EXPECT_FALSE(s.outputs.snapshots);

  EXPECT_TRUE(s.percolation.enabled);
  EXPECT_EQ(s.percolation.percolating_class, "fines");
  EXPECT_DOUBLE_EQ(s.percolation.er_delta_t, 1.5);
  EXPECT_DOUBLE_EQ(s.percolation.bed_bottom, 0.001);
  EXPECT_TRUE(s.segregation.enabled);
  EXPECT_EQ(s.segregation.large_class, "bed");
}

TEST_F(SceneValid, ResolvedJsonHoldsEveryParameter) {
  const auto j = nlohmann::json::parse(s.resolved_json);
  EXPECT_EQ(j["scene"]["name"], "vibrated-bed");
  EXPECT_DOUBLE_EQ(j["walls"]["floor"]["vibration"]["amplitude"].get<double>(), 0.00117);
  EXPECT_EQ(j["classes"]["bed"]["count"], 5000);
}

TEST(SceneDefaults, OptionalTablesAndKeys) {
  const SceneSpec s = parse_scene(kMinimal, "inline.toml");
  EXPECT_DOUBLE_EQ(s.dt, 0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.default_pair.damping, "tsuji");
  EXPECT_DOUBLE_EQ(s.default_pair.mu_s, 0);
  EXPECT_DOUBLE_EQ(s.outputs.observer_interval, 0.01);
  EXPECT_FALSE(s.percolation.enabled);
  EXPECT_FALSE(s.segregation.enabled);
  EXPECT_TRUE(s.walls.empty());
  EXPECT_EQ(s.file, "inline.toml");
  EXPECT_DOUBLE_EQ(s.max_overlap, 0.2);
}

TEST(SceneDefaults, MaxOverlapIsSetAndChecked) {
  EXPECT_DOUBLE_EQ(parse_scene(kMinimal, "inline.toml", {"scene.max_overlap=0.4"}).max_overlap, 0.4);
  EXPECT_THAT(parse_error(kMinimal, {"scene.max_overlap=-0.1"}), HasSubstr("scene.max_overlap"));
}

TEST(SceneDefaults, RebuildJoinIsTheBackendsUnlessSetWithinZeroToOne) {
  EXPECT_DOUBLE_EQ(parse_scene(kMinimal, "inline.toml", {}).rebuild_join, -1.0);
  EXPECT_DOUBLE_EQ(parse_scene(kMinimal, "inline.toml", {"scene.rebuild_join=0.6"}).rebuild_join, 0.6);
  EXPECT_THAT(parse_error(kMinimal, {"scene.rebuild_join=1.5"}), HasSubstr("scene.rebuild_join: must be in (0, 1]"));
  EXPECT_THAT(parse_error(kMinimal, {"scene.rebuild_join=0"}), HasSubstr("scene.rebuild_join"));
}

TEST(SceneDefaults, PrecisionIsDoubleUnlessMixedIsAsked) {
  EXPECT_FALSE(parse_scene(kMinimal, "inline.toml", {}).mixed_precision);
  EXPECT_FALSE(parse_scene(kMinimal, "inline.toml", {"scene.precision=\"double\""}).mixed_precision);
  EXPECT_TRUE(parse_scene(kMinimal, "inline.toml", {"scene.precision=\"mixed\""}).mixed_precision);
  EXPECT_THAT(parse_error(kMinimal, {"scene.precision=\"half\""}),
              HasSubstr("scene.precision: expected one of \"double\", \"mixed\" (got \"half\")"));
}

// ---------------------------------------------------------------------------------------------------
// Includes and overrides

TEST(SceneInclude, ChildOverridesBaseAndSetOverridesChild) {
  const SceneSpec s = load_scene(kData + "/child.toml", {"walls.floor.vibration.amplitude=0.002", "scene.name=\"swept\""});
  EXPECT_EQ(s.name, "swept");                                   // base, child, then --set
  EXPECT_DOUBLE_EQ(s.duration, 2.0);                            // base only
  EXPECT_EQ(s.seed, 7u);                                        // extra.toml
  EXPECT_DOUBLE_EQ(s.walls[0].vibration.amplitude, 0.002);      // base, child, then --set
  EXPECT_DOUBLE_EQ(s.walls[0].vibration.frequency, 10.0);       // base: tables merge key by key
  ASSERT_EQ(s.sinks.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sinks[0].below, -0.02);
  EXPECT_EQ(s.classes[0].where.file, kData + "/base.toml");
  EXPECT_EQ(s.file, kData + "/child.toml");
  EXPECT_THAT(s.resolved_json, Not(HasSubstr("include")));
}

TEST(SceneInclude, ChildValueReplacesBase) {
  const SceneSpec s = load_scene(kData + "/child.toml");
  EXPECT_EQ(s.name, "child");
  EXPECT_DOUBLE_EQ(s.walls[0].vibration.amplitude, 0.00117);
}

TEST(SceneInclude, ValueFromBaseKeepsItsFileInErrors) {
  // The domain shrinks below the bed's diameter: the error points at the diameter in base.toml.
  EXPECT_THAT(load_error("child.toml", {"domain.hi=[0.005, 0.1, 0.5]"}),
              HasSubstr("base.toml:21: classes.bed.diameter: diameter 0.0117 is larger than the smallest side"));
}

TEST(SceneInclude, ChildValueKeepsChildFileInErrors) {
  EXPECT_THAT(load_error("child.toml", {"walls.floor.vibration.frequency=-1"}),
              HasSubstr("--set: walls.floor.vibration.frequency: must be >= 0 (got -1)"));
  EXPECT_THAT(test::error_message([] { parse_scene("include = \"base.toml\"\n[walls.floor.vibration]\nstart = -1\n", "inline.toml", {}, kData); }),
              HasSubstr("inline.toml:3: walls.floor.vibration.start: must be >= 0"));
}

TEST(SceneInclude, Cycle) {
  EXPECT_THAT(load_error("cycle_a.toml"),
              AllOf(HasSubstr("cycle_b.toml:2: include: include cycle:"),
                    HasSubstr("cycle_a.toml -> " + kData + "/cycle_b.toml -> " + kData + "/cycle_a.toml")));
}

TEST(SceneInclude, MissingFile) {
  EXPECT_THAT(load_error("missing_include.toml"),
              AllOf(HasSubstr("missing_include.toml:3: include[1]: cannot open included file \"no_such_file.toml\"")));
}

TEST(SceneInclude, MissingTopLevelFile) {
  EXPECT_THAT(load_error("no_such_scene.toml"), HasSubstr("no_such_scene.toml: cannot open"));
}

TEST(SceneOverride, CreatesMissingTables) {
  const SceneSpec s = parse_scene(kMinimal, "inline.toml", {"sinks.s.below=-1", "output.snapshots=false"});
  EXPECT_FALSE(s.outputs.snapshots);
  ASSERT_EQ(s.sinks.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sinks[0].below, -1);
  EXPECT_EQ(s.sinks[0].where.file, "--set");
  EXPECT_THAT(parse_error(kMinimal, {"percolation.bed_class=\"bed\""}),
              HasSubstr("--set: percolation.percolating_class: required key missing from [percolation]"));
}

TEST(SceneOverride, UnknownKey) {
  EXPECT_THAT(load_error("child.toml", {"walls.floor.vibration.amplitud=1"}),
              HasSubstr("--set: walls.floor.vibration.amplitud: unknown key; allowed here: amplitude, axis, frequency, start"));
}

TEST(SceneOverride, BadSyntax) {
  EXPECT_THAT(parse_error(kMinimal, {"scene.duration"}),
              AllOf(HasSubstr("--set: bad override \"scene.duration\""), HasSubstr("dotted.key=value")));
  EXPECT_THAT(parse_error(kMinimal, {"scene.duration=abc"}),
              AllOf(HasSubstr("--set: scene.duration: cannot parse value \"abc\"")));
  EXPECT_THAT(parse_error(kMinimal, {"scene..duration=1"}), HasSubstr("--set: scene..duration: bad override key"));
  EXPECT_THAT(parse_error(kMinimal, {"scene.name.x=1"}), HasSubstr("--set: scene.name.x: scene.name is a string, not a table"));
}

// ---------------------------------------------------------------------------------------------------
// Errors: file, line, dotted key, what was expected

TEST(SceneErrors, MessageFormat) {
  EXPECT_EQ(parse_error(with("diameter = 0.01", "diameter = -0.001")),
            at_line("diameter = 0.01") + " classes.bed.diameter: must be > 0 (got -0.001)");
}

TEST(SceneErrors, UnknownKey) {
  EXPECT_THAT(parse_error(with("gamma_n = 0.3", "gamma_n = 0.3\ngama = 1")),
              HasSubstr("inline.toml:13: contact.default.gama: unknown key; allowed here: damping, gamma_n, mu_r, mu_s"));
  const std::string wall = "[walls.floor]\ntype = \"plane\"\nmaterial = \"glass\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n";
  EXPECT_THAT(parse_error(kMinimal + wall + "vibration = { amplitud = 1 }\n"),
              HasSubstr("inline.toml:25: walls.floor.vibration.amplitud: unknown key; allowed here: amplitude, axis, frequency, start"));
  EXPECT_THAT(parse_error(kMinimal + wall + "radius = 1\n"),
              HasSubstr("inline.toml:25: walls.floor.radius: radius is not a key of a plane wall; allowed here:"));
  EXPECT_THAT(parse_error(kMinimal + "[sceen]\n"), HasSubstr("inline.toml:20: sceen: unknown key"));
}

TEST(SceneErrors, WrongType) {
  EXPECT_THAT(parse_error(with("density = 2500", "density = \"heavy\"")),
              HasSubstr(at_line("density = 2500") + " materials.glass.density: expected a number, got a string"));
  EXPECT_THAT(parse_error(with("lo = [0, 0, 0]", "lo = [0, \"a\", 0]")),
              HasSubstr(at_line("lo = [0, 0, 0]") + " domain.lo[1]: expected a number, got a string"));
  EXPECT_THAT(parse_error(with("lo = [0, 0, 0]", "lo = [0, 0]")),
              HasSubstr("domain.lo: expected an array of 3 numbers, got 2 values"));
  EXPECT_THAT(parse_error(with("name = \"t\"", "name = 3")), HasSubstr("scene.name: expected a string, got an integer"));
}

TEST(SceneErrors, MissingRequired) {
  EXPECT_THAT(parse_error(with("count = 100", "")),
              HasSubstr(at_line("[classes.bed]") + " classes.bed.count: required: class \"bed\" is placed by insert.bed"));
  EXPECT_THAT(parse_error(with("[contact.default]\ngamma_n = 0.3", "")),
              HasSubstr("inline.toml: contact: required key missing from the top level"));
  EXPECT_THAT(parse_error(with("diameter = 0.01", "")),
              HasSubstr(at_line("[classes.bed]") + " classes.bed.diameter: required key missing"));
}

TEST(SceneErrors, FloatForInteger) {
  EXPECT_THAT(parse_error(with("count = 100", "count = 2.5")),
              HasSubstr(at_line("count = 100") + " classes.bed.count: expected an integer, got a float (2.5)"));
}

TEST(SceneErrors, BadEnumString) {
  EXPECT_THAT(parse_error(with("gamma_n = 0.3", "gamma_n = 0.3\ndamping = \"tsuj\"")),
              HasSubstr("inline.toml:13: contact.default.damping: expected one of \"tsuji\", \"viscous\" (got \"tsuj\")"));
  EXPECT_THAT(parse_error(with("region = { shape = \"box\", lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }", "region = { shape = \"sphere\" }")),
              HasSubstr("insert.bed.region.shape: expected one of \"box\", \"cylinder\" (got \"sphere\")"));
}

TEST(SceneErrors, UnknownReference) {
  EXPECT_THAT(parse_error(with("material = \"glass\"", "material = \"glas\"")),
              HasSubstr(at_line("material = \"glass\"") + " classes.bed.material: unknown material \"glas\"; defined: glass"));
  EXPECT_THAT(parse_error(with("class = \"bed\"", "class = \"bead\"")),
              HasSubstr(at_line("class = \"bed\"") + " insert.bed.class: unknown class \"bead\"; defined: bed"));
}

TEST(SceneErrors, InsertionCountsMustSumToClassCount) {
  const std::string two = "[insert.a]\nclass = \"bed\"\ncount = 60\nregion = { lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }\n"
                          "[insert.b]\nclass = \"bed\"\ncount = 30\nregion = { lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }\n";
  const std::string without = kMinimal.substr(0, kMinimal.find("[insert.bed]"));
  EXPECT_THAT(parse_error(without + two),
              HasSubstr(at_line("[classes.bed]") + " classes.bed: count = 100 particles, but its insertions (insert.a, insert.b) place 90"));
  const std::string omitted = "[insert.c]\nclass = \"bed\"\nregion = { lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }\n";
  EXPECT_THAT(parse_error(kMinimal + omitted), HasSubstr("insert.bed.count: required: class \"bed\" has 2 insertions"));
  EXPECT_THAT(parse_error(without), HasSubstr("classes.bed: count = 100 particles, but its insertions (none) place 0"));
}

TEST(SceneErrors, TomlSyntax) {
  EXPECT_THAT(parse_error(with("duration = 1.0", "duration = ")),
              AllOf(HasSubstr("inline.toml:3: TOML syntax error:"), HasSubstr("expected")));
}

TEST(SceneErrors, HiNotAboveLo) {
  EXPECT_THAT(parse_error(with("hi = [0.1, 0.1, 0.5]", "hi = [0.1, 0.0, 0.5]")),
              HasSubstr(at_line("hi = [0.1, 0.1, 0.5]") + " domain.hi: must be > lo on every axis (got hi[1] = 0 <= lo[1] = 0)"));
  EXPECT_THAT(parse_error(with("region = { shape = \"box\", lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }",
                               "region = { lo = [0, 0, 0.2], hi = [0.1, 0.1, 0.1] }")),
              HasSubstr("insert.bed.region.hi: must be > lo on every axis (got hi[2] = 0.1 <= lo[2] = 0.2)"));
}

TEST(SceneErrors, DiameterLargerThanDomain) {
  EXPECT_THAT(parse_error(with("diameter = 0.01", "diameter = 0.2")),
              HasSubstr(at_line("diameter = 0.01") + " classes.bed.diameter: diameter 0.2 is larger than the smallest side of the domain (0.1)"));
}

TEST(SceneErrors, RegionOutsideDomain) {
  const std::string region = "region = { shape = \"box\", lo = [0, 0, 0], hi = [0.1, 0.1, 0.5] }";
  EXPECT_THAT(parse_error(with(region, "region = { lo = [0, 0, 0.6], hi = [0.1, 0.1, 0.9] }")),
              HasSubstr(at_line(region) + " insert.bed.region: lies outside the domain along z"));
  // above_top: z is an offset above the bed, only x and y are checked
  EXPECT_NO_THROW(parse_scene(with(region, "region = { lo = [0, 0, 0.6], hi = [0.1, 0.1, 0.9], above_top = true }"),
                              "inline.toml", {}, kData));
}

TEST(SceneErrors, OtherBounds) {
  EXPECT_THAT(parse_error(with("poisson = 0.3", "poisson = 0.5")), HasSubstr("materials.glass.poisson: must be in (-1, 0.5) (got 0.5)"));
  EXPECT_THAT(parse_error(with("duration = 1.0", "duration = 0")), HasSubstr("scene.duration: must be > 0 (got 0)"));
  EXPECT_THAT(parse_error(with("class = \"bed\"", "class = \"bed\"\ntime = 1.0")), HasSubstr("insert.bed.time: must be < scene.duration"));
  EXPECT_THAT(parse_error(kMinimal + "[sinks.s]\naxis = \"z\"\n"), HasSubstr("inline.toml:20: sinks.s: give below, above or both"));
  EXPECT_THAT(parse_error(kMinimal + "[percolation]\nbed_class = \"bed\"\npercolating_class = \"bed\"\n"),
              HasSubstr("inline.toml:22: percolation.percolating_class: must differ from bed_class"));
  EXPECT_THAT(parse_error(kMinimal + "[walls.w]\ntype = \"plane\"\nmaterial = \"glass\"\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\n"),
              HasSubstr("inline.toml:24: walls.w.normal: must be non-zero"));
  EXPECT_THAT(parse_error(with("hi = [0.1, 0.1, 0.5]", "hi = [0.1, 0.1, 0.5]\nperiodic = [\"x\", \"x\"]")),
              HasSubstr("domain.periodic[1]: axis \"x\" listed twice"));
}

}  // namespace
}  // namespace sievelab
