// Drawing snapshots (issue 7 section 4): colour maps applied as configured (field, map, range), class
// colours, walls at their vibrated positions, cameras from presets and TOML files, the deck with its
// apertures, 2D superellipse outlines, animations through ffmpeg.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/deck_mesh.hpp"
#include "render/renderer.hpp"
#include "render/snapshot_scene.hpp"
#include "render/superellipse_outlines.hpp"
#include "render/video_writer.hpp"
#include "tests/common/error_message.hpp"
#include "tests/io/io_test_util.hpp"

namespace sievelab {
namespace {

ParticleFrame three_particles() {
  ParticleFrame f;
  f.box_lo = {0, 0, 0};
  f.box_hi = {0.1, 0.1, 0.1};
  f.time = 0.25;
  f.position = {{0.02, 0.05, 0.05}, {0.05, 0.05, 0.05}, {0.08, 0.05, 0.05}};
  f.velocity = {{0, 0, 0}, {0.3, 0, 0.4}, {0, 1.0, 0}};  // speeds 0, 0.5, 1
  f.radius = {0.005, 0.006, 0.007};
  f.id = {0, 1, 2};
  f.class_id = {0, 1, 0};
  f.scene_id = {0, 0, 0};
  return f;
}

bool same(const render::Rgb& a, const render::Rgb& b) {
  return std::abs(a[0] - b[0]) < 1e-6 && std::abs(a[1] - b[1]) < 1e-6 && std::abs(a[2] - b[2]) < 1e-6;
}

TEST(SceneDrawing, ColourMapsAreAppliedAsConfigured) {
  const ParticleFrame f = three_particles();
  render::ColorSpec c;
  c.by = "speed";
  c.map = "coolwarm";
  render::SnapshotDrawing d = render::draw_snapshot(f, nullptr, c);
  const render::ColorMap coolwarm = render::ColorMap::named("coolwarm");
  EXPECT_EQ(d.range, std::make_pair(0.0, 1.0));  // speed from 0 to the largest
  EXPECT_EQ(d.unit, "m/s");
  EXPECT_TRUE(same(d.list.spheres[0].color, coolwarm(0.0)));
  EXPECT_TRUE(same(d.list.spheres[1].color, coolwarm(0.5)));
  EXPECT_TRUE(same(d.list.spheres[2].color, coolwarm(1.0)));
  c.range = std::make_pair(0.5, 0.75);  // a given range clamps
  c.map = "viridis";
  d = render::draw_snapshot(f, nullptr, c);
  const render::ColorMap viridis = render::ColorMap::named("viridis");
  EXPECT_TRUE(same(d.list.spheres[0].color, viridis(0.0)));
  EXPECT_TRUE(same(d.list.spheres[1].color, viridis(0.0)));
  EXPECT_TRUE(same(d.list.spheres[2].color, viridis(1.0)));
  c = render::ColorSpec{};
  c.by = "radius";
  d = render::draw_snapshot(f, nullptr, c);
  EXPECT_TRUE(same(d.list.spheres[1].color, viridis(0.5)));
  d = render::draw_snapshot(f, nullptr, render::ColorSpec{});  // by class
  EXPECT_TRUE(same(d.list.spheres[0].color, render::class_color(0)));
  EXPECT_TRUE(same(d.list.spheres[1].color, render::class_color(1)));
  EXPECT_TRUE(same(d.list.spheres[2].color, d.list.spheres[0].color));
  EXPECT_FALSE(same(render::class_color(0), render::class_color(1)));
  // Two ends of viridis: dark violet and yellow.
  EXPECT_GT(viridis(0)[2], viridis(0)[1]);
  EXPECT_GT(viridis(1)[0], 0.9f);
  c.by = "temperature";
  EXPECT_NE(test::error_message([&] { render::draw_snapshot(f, nullptr, c); }).find("cannot colour by 'temperature'"),
            std::string::npos);
  c.by = "speed";
  c.map = "jet";
  EXPECT_NE(test::error_message([&] { render::draw_snapshot(f, nullptr, c); }).find("unknown colour map 'jet'"), std::string::npos);
}

TEST(SceneDrawing, WallsComeFromTheSceneAtTheirVibratedPosition) {
  const ParticleFrame f = three_particles();
  // A floor vibrating at A = 1 mm, f = 1 Hz from t = 0: at t = 0.25 s it is up by exactly A.
  const nlohmann::json params = {
      {"walls",
       {{"floor", {{"type", "plane"}, {"point", {0, 0, 0}}, {"normal", {0, 0, 1}},
                   {"vibration", {{"amplitude", 0.001}, {"frequency", 1.0}, {"axis", {0, 0, 1}}}}}},
        {"tube", {{"type", "cylinder"}, {"axis_point", {0.05, 0.05, 0}}, {"axis", {0, 0, 1}}, {"radius", 0.04}}}}}};
  const render::SnapshotDrawing d = render::draw_snapshot(f, params, render::ColorSpec{});
  ASSERT_FALSE(d.list.triangles.empty());
  int floor_vertices = 0;
  double max_r_err = 0;
  for (const render::Vertex& v : d.list.triangles) {
    if (v.normal[2] > 0.99f) {  // the floor: its normal is +z
      ++floor_vertices;
      EXPECT_NEAR(v.position[2], 0.001, 1e-7);
    } else {  // the cylinder: on its radius, normals pointing in
      const double dx = v.position[0] - 0.05, dy = v.position[1] - 0.05;
      max_r_err = std::max(max_r_err, std::abs(std::hypot(dx, dy) - 0.04));
      EXPECT_LT(dx * v.normal[0] + dy * v.normal[1], 0.0);
    }
  }
  EXPECT_EQ(floor_vertices, 6);
  EXPECT_LT(max_r_err, 1e-6);
  EXPECT_EQ(d.list.lines.size(), 24u);  // the domain box's 12 edges
  nlohmann::json bad = params;
  bad["walls"]["floor"]["normal"] = {0, 1};
  EXPECT_NE(test::error_message([&] { render::draw_snapshot(f, bad, render::ColorSpec{}); }).find("wall 'floor': normal"),
            std::string::npos);
}

TEST(SceneDrawing, CameraPresetsAndTomlFiles) {
  const render::Bounds b{{0, 0, 0}, {0.1, 0.2, 0.3}};
  const render::Camera cut = render::camera_preset("bed-cutaway", b, 16.0 / 9);
  ASSERT_TRUE(cut.cut.has_value());
  EXPECT_EQ(cut.cut->point, (render::Vec3d{0.05, 0.1, 0.15}));
  EXPECT_TRUE(render::camera_preset("screen-side", b, 2.0).orthographic);
  EXPECT_NE(test::error_message([&] { render::camera_preset("fisheye", b, 1.0); }).find("unknown camera preset 'fisheye'"),
            std::string::npos);
  EXPECT_EQ(render::scene_camera_preset(nullptr), "packing-box");
  EXPECT_EQ(render::scene_camera_preset({{"walls", {{"tube", {{"type", "cylinder"}}}}}}), "bed-cutaway");
  EXPECT_EQ(render::scene_camera_preset({{"walls", {{"floor", {{"type", "plane"}}}}}, {"deck", {{"main", {{"length", 0.6}}}}}}),
            "screen-side");
  const test::TempDir tmp;
  std::ofstream(tmp.path("cam.toml")) << "[camera]\npreset = \"top\"\northo_height = 0.5\nup = [1, 0, 0]\n";
  const render::Camera top = render::load_camera_toml(tmp.path("cam.toml"), b, 1.0);
  EXPECT_TRUE(top.orthographic);
  EXPECT_EQ(top.ortho_height, 0.5);
  EXPECT_EQ(top.up, (render::Vec3d{1, 0, 0}));
  std::ofstream(tmp.path("typo.toml")) << "[camera]\n\nfov = 40\n";
  EXPECT_NE(test::error_message([&] { render::load_camera_toml(tmp.path("typo.toml"), b, 1.0); }).find("typo.toml:3: camera.fov: unknown key"),
            std::string::npos);
  std::ofstream(tmp.path("type.toml")) << "[camera]\neye = [1, 2]\n";
  EXPECT_NE(test::error_message([&] { render::load_camera_toml(tmp.path("type.toml"), b, 1.0); }).find("camera.eye: expected an array of 3"),
            std::string::npos);
}

TEST(SceneDrawing, SuperellipseOutlinesEncloseTheirArea) {
  // Eq. 7.2: A = 4ab Gamma(1 + 1/eta)^2 / Gamma(1 + 2/eta).
  const render::Superellipse2D s{0.1, -0.2, 0.02, 0.01, 3.0, 0.7, 4};
  const auto p = render::superellipse_outline(s, 2000);
  double area = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
  }
  const double exact = 4 * s.a * s.b * std::pow(std::tgamma(1 + 1 / s.eta), 2) / std::tgamma(1 + 2 / s.eta);
  EXPECT_NEAR(area / exact, 1.0, 1e-4);
  // Drawn: an ellipse (eta = 2) fills pi a b of the picture.
  render::DrawList list;
  const render::Superellipse2D e{0, 0, 0.02, 0.01, 2.0, 0.3, -1};
  const render::Bounds bb = render::draw_superellipses(list, {e}, "orientation", "viridis");
  render::Camera cam = render::superellipse_camera(bb, 1.0);
  cam.ortho_height = 0.05;  // 400 px over 5 cm
  auto renderer = render::make_renderer(400, 400);
  const render::Image img = renderer->draw(list, cam);
  long filled = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) filled += !(img.rgb[i] == 255 && img.rgb[i + 1] == 255 && img.rgb[i + 2] == 255);
  const double px = 400 / 0.05;
  EXPECT_NEAR(filled / (M_PI * 0.02 * 0.01 * px * px), 1.0, 0.03);
  EXPECT_NE(test::error_message([&] { render::draw_superellipses(list, {e}, "contacts", "viridis"); }).find("contacts"),
            std::string::npos);
}

#ifdef SIEVELAB_RENDER_HAS_DECK
TEST(SceneDrawing, DeckTopFaceLeavesItsAperturesOpen) {
  const nlohmann::json deck = {{"origin", {0, 0, 0}}, {"inclination_deg", 0.0}, {"length", 0.05}, {"thickness", 0.002},
                               {"aperture", {0.0035, 0.0035}}, {"bar", 0.003}};
  const DeckGeometry g = render::deck_from_json("main", deck);
  std::vector<render::Vertex> tri;
  render::add_deck(tri, g, 0.0, 0.026, {0, 0, 0}, {0.5f, 0.5f, 0.5f});
  // Area of the top face (normal +z at h = 0) = plate minus the apertures.
  double top = 0;
  for (std::size_t k = 0; k + 2 < tri.size(); k += 3) {
    if (tri[k].normal[2] < 0.99f || std::abs(tri[k].position[2]) > 1e-9) continue;
    const auto& a = tri[k].position;
    const auto& b = tri[k + 1].position;
    const auto& c = tri[k + 2].position;
    top += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));  // > 0: counter-clockwise from +z
  }
  const double holes = g.rows * 4 * 0.0035 * 0.0035;  // 4 apertures across 26 mm (pitch 6.5 mm)
  EXPECT_NEAR(top, 0.026 * 0.05 - holes, 1e-9);
  nlohmann::json bad = deck;
  bad.erase("bar");
  EXPECT_NE(test::error_message([&] { render::deck_from_json("main", bad); }).find("deck 'main': no bar"), std::string::npos);
}
#endif

TEST(SceneDrawing, AnimationsGoThroughFfmpeg) {
  const test::TempDir tmp;
  const std::string mp4 = tmp.path("a.mp4");
  EXPECT_NE(test::error_message([&] { render::VideoWriter(mp4, 65, 64, 25); }).find("even"), std::string::npos);
  auto renderer = render::make_renderer(64, 48);
  render::DrawList list;
  list.spheres.push_back({{0, 0, 0}, 0.01f, {1, 0, 0}});
  render::Camera cam;
  cam.eye = {0, -0.1, 0};
  cam.target = {0, 0, 0};
  {
    render::VideoWriter video(mp4, 64, 48, 10);
    for (int i = 0; i < 5; ++i) {
      list.spheres[0].centre[0] = 0.005f * i;
      video.add(renderer->draw(list, cam));
    }
    EXPECT_FALSE(std::filesystem::exists(mp4));  // not before it is complete
    video.finish();
    EXPECT_EQ(video.frames(), 5);
  }
  ASSERT_TRUE(std::filesystem::exists(mp4));
  std::ifstream in(mp4, std::ios::binary);
  char head[12] = {0};
  in.read(head, 12);
  EXPECT_EQ(std::string(head + 4, 4), "ftyp");  // an MP4 (ISO base media) file
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"a.mp4"});
  {
    render::VideoWriter abandoned(tmp.path("b.mp4"), 64, 48, 10);
    abandoned.add(renderer->draw(list, cam));
  }  // destroyed without finish(): nothing left behind
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"a.mp4"});
}

}  // namespace
}  // namespace sievelab
