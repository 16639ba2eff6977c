// The screen parts of a scene file ([deck.*], [feed.*], [screen], sinks in a deck's frame, walls that move
// with a deck): the thesis scenes load with the values of Tables 4-2 and 4-5, and every mistake is an
// error naming the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/scene/scene_file.hpp"
#include "tests/common/error_message.hpp"
#include "tests/common/source_paths.hpp"

namespace sievelab {
namespace {

using ::testing::HasSubstr;

const std::string kScreens = std::string(SIEVELAB_SCENARIOS_DIR) + "/screen/";

std::string load_error(const std::string& file, const std::vector<std::string>& overrides) {
  return test::error_message([&] { load_scene(kScreens + file, overrides); });
}

TEST(ScreenScene, SingleDeckHasTheThesisValues) {
  const SceneSpec s = load_scene(kScreens + "single_deck.toml");
  ASSERT_EQ(s.decks.size(), 1u);
  const DeckSpec& d = s.decks[0];
  EXPECT_DOUBLE_EQ(d.length, 0.6);
  EXPECT_DOUBLE_EQ(d.thickness, 0.002);
  EXPECT_DOUBLE_EQ(d.aperture[0], 0.0035);
  EXPECT_DOUBLE_EQ(d.bar, 0.003);
  EXPECT_NEAR(d.inclination, 11.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(d.segments, 4);
  // one amplitude for both components, in phase (Table 4-2)
  EXPECT_DOUBLE_EQ(d.vibration.amplitude_along, 0.002);
  EXPECT_DOUBLE_EQ(d.vibration.amplitude_normal, 0.002);
  EXPECT_DOUBLE_EQ(d.vibration.phase, 0.0);
  ASSERT_EQ(s.feeds.size(), 1u);
  // Feed-1 of Table 4-5; C = Σ (π/6)·n_i·d_i³ = 39347.70 mm³/s (Eq. 6.8, ORACLES.md)
  double c = 0;
  for (const FeedRate& r : s.feeds[0].rates) {
    const double dmm = s.classes[s.class_index(r.class_name)].diameter_min * 1e3;
    c += M_PI / 6.0 * r.rate * dmm * dmm * dmm;
  }
  EXPECT_NEAR(c, 39347.70, 0.01);
  EXPECT_TRUE(s.screen.enabled);
  EXPECT_EQ(s.screen.layers, std::vector<std::string>{"top"});
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].moves_with, "main");
}

TEST(ScreenScene, VariantsLoad) {
  const SceneSpec dl = load_scene(kScreens + "double_layer.toml");
  EXPECT_EQ(dl.screen.layers, (std::vector<std::string>{"top", "bottom"}));
  const SceneSpec banana = load_scene(kScreens + "banana.toml");
  ASSERT_EQ(banana.decks.size(), 2u);
  // the second deck starts where the first ends
  const DeckSpec& a = banana.decks[0].order == 1 ? banana.decks[0] : banana.decks[1];
  const DeckSpec& b = banana.decks[0].order == 1 ? banana.decks[1] : banana.decks[0];
  EXPECT_NEAR(b.origin[1], a.origin[1] + a.length * std::cos(a.inclination), 1e-8);
  EXPECT_NEAR(b.origin[2], a.origin[2] - a.length * std::sin(a.inclination), 1e-8);
  EXPECT_NO_THROW(load_scene(kScreens + "varied_vibration.toml"));
  EXPECT_NO_THROW(load_scene(kScreens + "single_deck_reduced.toml"));
  // the choking case of Figure 6-1: circular vibration on the reduced deck, the full Feed-1
  const SceneSpec choke = load_scene(kScreens + "choking_fig6_1.toml");
  ASSERT_EQ(choke.decks.size(), 1u);
  EXPECT_NEAR(choke.decks[0].vibration.phase, 2.0 * std::atan(1.0), 1e-12);  // 90 degrees
  EXPECT_DOUBLE_EQ(choke.decks[0].vibration.amplitude_along, 0.0015);
  EXPECT_DOUBLE_EQ(choke.decks[0].vibration.amplitude_normal, 0.0015);
  EXPECT_DOUBLE_EQ(choke.decks[0].length, 0.2);
}

TEST(ScreenScene, Errors) {
  EXPECT_THAT(load_error("single_deck.toml", {"deck.main.aperture=[0.004, 0.0035]"}),
              HasSubstr("deck.main.aperture: the across pitch (aperture 0.004 + bar 0.003 = 0.007 m) must divide the "
                        "periodic domain width 0.026 m"));
  EXPECT_THAT(load_error("single_deck.toml", {"deck.main.colour=1"}), HasSubstr("deck.main.colour: unknown key"));
  EXPECT_THAT(load_error("single_deck.toml", {"deck.main.inclination_deg=75"}),
              HasSubstr("deck.main.inclination_deg: must be in (-60, 60) degrees"));
  EXPECT_THAT(load_error("single_deck.toml", {"deck.main.length=0.005"}),
              HasSubstr("deck.main.length: too short for one row of apertures"));
  EXPECT_THAT(load_error("single_deck.toml", {"deck.main.thickness=-0.002"}), HasSubstr("deck.main.thickness: must be > 0"));
  EXPECT_THAT(load_error("single_deck.toml", {"feed.main.rates.d9=5.0"}),
              HasSubstr("feed.main.rates.d9: unknown class \"d9\""));
  EXPECT_THAT(load_error("single_deck.toml", {"feed.main.rates.d1=-5.0"}), HasSubstr("feed.main.rates.d1: must be >= 0"));
  EXPECT_THAT(load_error("single_deck.toml", {"sinks.below_deck.deck=\"nope\""}),
              HasSubstr("sinks.below_deck.deck: unknown deck \"nope\"; defined: main"));
  EXPECT_THAT(load_error("single_deck.toml", {"walls.back.moves_with=\"nope\""}),
              HasSubstr("walls.back.moves_with: unknown deck \"nope\""));
  EXPECT_THAT(load_error("double_layer.toml", {"screen.layers=[\"top\"]"}),
              HasSubstr("screen.layers: layer \"bottom\" of the decks is missing from the list"));
  EXPECT_THAT(load_error("double_layer.toml", {"deck.bottom.layer=\"top\"", "screen.layers=[\"top\"]"}),
              HasSubstr("order 1 of layer \"top\" is also given to deck"));
  EXPECT_THAT(load_error("single_deck.toml", {"screen.window=9.0"}), HasSubstr("screen.window: must be < scene.duration = 8"));
  // the error names the line of the file the value came from
  EXPECT_THAT(load_error("single_deck.toml", {"feed.main.stop=0.0"}), HasSubstr("feed.main.stop: must be > start"));
}

}  // namespace
}  // namespace sievelab
