// The OSMesa renderer on known scenes (issue 7 section 4): the PNG decodes with the right size, a
// sphere's silhouette covers pi r^2 pixels within 3 % (orthographic and perspective), colours come out
// where they were put, one draw call handles many spheres, cut-away planes remove particles.
#include <gtest/gtest.h>

#include <cmath>

#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "tests/common/error_message.hpp"
#include "tests/io/io_test_util.hpp"

namespace sievelab {
namespace {

using render::Camera;
using render::DrawList;
using render::Image;

long non_background_pixels(const Image& img, const render::Rgb& bg) {
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      bool same = true;
      for (int k = 0; k < 3; ++k) same &= std::abs(p[k] - std::lround(bg[k] * 255)) <= 1;
      n += !same;
    }
  return n;
}

DrawList one_sphere(float r, const render::Rgb& color) {
  DrawList list;
  list.spheres.push_back({{0.0f, 0.0f, 0.0f}, r, color});
  list.background = {1, 1, 1};
  return list;
}

TEST(Renderer, PngOfASphereDecodesWithTheRightSizeAndSilhouetteAreaOrthographic) {
  const test::TempDir tmp;
  const int w = 320, h = 240;
  const float r = 0.01f;
  Camera cam;
  cam.orthographic = true;
  cam.eye = {0, 0, 1};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.ortho_height = 0.06;  // 240 px over 6 cm: r = 40 px
  auto renderer = render::make_renderer(w, h);
  render::write_png(tmp.path("s.png"), renderer->draw(one_sphere(r, {0.8f, 0.2f, 0.1f}), cam));
  const Image img = render::read_png(tmp.path("s.png"));
  ASSERT_EQ(img.width, w);
  ASSERT_EQ(img.height, h);
  const double r_px = r * h / cam.ortho_height;
  EXPECT_NEAR(non_background_pixels(img, {1, 1, 1}) / (M_PI * r_px * r_px), 1.0, 0.03);
}

TEST(Renderer, SilhouetteAreaPerspective) {
  const int w = 400, h = 300;
  const float r = 0.02f;
  Camera cam;
  cam.eye = {0.0, -0.3, 0.1};
  cam.target = {0, 0, 0};
  cam.fov_deg = 30;
  auto renderer = render::make_renderer(w, h);
  const Image img = renderer->draw(one_sphere(r, {0.2f, 0.4f, 0.9f}), cam);
  // The silhouette of a sphere at the view centre is a circle of angular radius asin(r/d).
  const double d = std::sqrt(0.3 * 0.3 + 0.1 * 0.1);
  const double rho = 0.5 * h * std::tan(std::asin(r / d)) / std::tan(0.5 * cam.fov_deg * M_PI / 180);
  EXPECT_NEAR(non_background_pixels(img, {1, 1, 1}) / (M_PI * rho * rho), 1.0, 0.03);
}

TEST(Renderer, ColoursLandWhereTheyWerePut) {
  DrawList list;
  list.background = {0, 0, 0};
  list.spheres.push_back({{-0.02f, 0.0f, 0.0f}, 0.01f, {1.0f, 0.0f, 0.0f}});
  list.spheres.push_back({{0.02f, 0.0f, 0.0f}, 0.01f, {0.0f, 0.0f, 1.0f}});
  // An unlit (flat) triangle keeps its exact colour.
  const render::Rgb green{0.0f, 0.6f, 0.0f};
  for (const std::array<float, 3> p : {std::array<float, 3>{-0.01f, 0.015f, 0}, {0.01f, 0.015f, 0}, {0.0f, 0.025f, 0}})
    list.triangles.push_back({p, {0, 0, 0}, green});
  list.cull_back_faces = false;
  Camera cam;
  cam.orthographic = true;
  cam.eye = {0, 0, 1};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.ortho_height = 0.06;
  auto renderer = render::make_renderer(240, 240);
  const Image img = renderer->draw(list, cam);
  const auto at = [&](double x, double y) {  // world (x, y) to pixel
    return img.pixel(static_cast<int>(120 + x / 0.06 * 240), static_cast<int>(120 - y / 0.06 * 240));
  };
  const std::uint8_t* left = at(-0.02, -0.004);
  const std::uint8_t* right = at(0.02, -0.004);
  EXPECT_GT(left[0], 100);
  EXPECT_LT(left[2], 60);
  EXPECT_GT(right[2], 100);
  EXPECT_LT(right[0], 60);
  const std::uint8_t* tri = at(0.0, 0.02);
  EXPECT_NEAR(tri[0], 0, 1);
  EXPECT_NEAR(tri[1], 153, 1);
  EXPECT_NEAR(tri[2], 0, 1);
  EXPECT_EQ(at(0.0, -0.025)[0], 0);  // background
}

TEST(Renderer, ManySpheresInOneCallAndTheCutAwayRemovesHalf) {
  DrawList list;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) list.spheres.push_back({{0.01f * i, 0.01f * j, 0.0f}, 0.004f, {0.5f, 0.5f, 0.5f}});
  Camera cam;
  cam.orthographic = true;
  cam.eye = {0.045, 0.045, 1};
  cam.target = {0.045, 0.045, 0};
  cam.up = {0, 1, 0};
  cam.ortho_height = 0.105;
  auto renderer = render::make_renderer(420, 420);
  const long all = non_background_pixels(renderer->draw(list, cam), {1, 1, 1});
  const double r_px = 0.004 * 420 / 0.105;  // 16 px
  EXPECT_NEAR(all / (100 * M_PI * r_px * r_px), 1.0, 0.03);
  cam.cut = render::CutPlane{{0.0, 0.045, 0.0}, {0, -1, 0}};  // removes the spheres with y < 0.045
  const long half = non_background_pixels(renderer->draw(list, cam), {1, 1, 1});
  EXPECT_NEAR(static_cast<double>(half) / all, 0.5, 0.01);
}

TEST(Renderer, BadSizesAndFilesAreErrors) {
  EXPECT_NE(test::error_message([] { render::make_renderer(0, 10); }).find("out of range"), std::string::npos);
  EXPECT_NE(test::error_message([] { render::make_renderer(10, 10, "vulkan"); }).find("unknown renderer backend"),
            std::string::npos);
  const test::TempDir tmp;
  EXPECT_NE(test::error_message([&] { render::read_png(tmp.path("none.png")); }).find("does not exist"), std::string::npos);
  Image bad;
  EXPECT_THROW(render::write_png(tmp.path("bad.png"), bad), std::invalid_argument);
  EXPECT_TRUE(tmp.entries().empty());
}

}  // namespace
}  // namespace sievelab
