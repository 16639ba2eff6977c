// Render benchmark (issue 7 section 1): one 1920 x 1080 frame of 100 000 spheres (a poured bed, three size
// classes) through the OSMesa renderer, target < 2 s on 2 cores; and an animation through ffmpeg (libx264)
// of a moving bed, in frames per second. Prints JSON with the machine (bench/common/machine_info.hpp).
// Usage: bench_render [spheres] [animation_frames] [animation_spheres]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>

#include "bench/common/machine_info.hpp"
#include "bench/render/lscpu.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "render/video_writer.hpp"

using namespace sievelab;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// n spheres of diameters 4, 6 and 10 mm at random in a bed 0.4 m long, 0.15 m wide and deep enough for a
// solid fraction of about 0.55 (overlaps are allowed: only drawing is measured).
render::DrawList bed(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  const float radii[3] = {0.002f, 0.003f, 0.005f};
  double volume = 0;
  render::DrawList list;
  list.spheres.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = static_cast<int>(i % 3);
    list.spheres[i].radius = radii[c];
    list.spheres[i].color = render::class_color(c);
    volume += 4.0 / 3.0 * M_PI * std::pow(radii[c], 3);
  }
  const float height = static_cast<float>(volume / 0.55 / (0.4 * 0.15));
  for (render::SphereItem& s : list.spheres) s.centre = {0.15f * u(rng), 0.4f * u(rng), height * u(rng)};
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 50;
  const std::size_t n_anim = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 20000;
  nlohmann::json out;
  out["machine"] = bench::machine_info();
  out["lscpu"] = bench::lscpu_summary();
  const char* lp = std::getenv("LP_NUM_THREADS");
  out["LP_NUM_THREADS"] = lp ? lp : "unset (llvmpipe: one thread per core)";

  auto t0 = std::chrono::steady_clock::now();
  auto renderer = render::make_renderer(1920, 1080);
  out["context_s"] = seconds_since(t0);
  out["renderer"] = renderer->description();

  const render::DrawList list = bed(n, 1);
  std::array<double, 3> lo, hi;
  list.bounds(lo, hi);
  const render::Camera cam = render::camera_preset("packing-box", {lo, hi}, 1920.0 / 1080.0);
  std::vector<double> times;
  render::Image img;
  for (int rep = 0; rep < 4; ++rep) {  // the first draw compiles the shaders' machine code
    t0 = std::chrono::steady_clock::now();
    img = renderer->draw(list, cam);
    times.push_back(seconds_since(t0));
  }
  const std::string png = (std::filesystem::temp_directory_path() / "bench_render_frame.png").string();
  t0 = std::chrono::steady_clock::now();
  render::write_png(png, img);
  const double png_s = seconds_since(t0);
  if (const char* keep = std::getenv("BENCH_RENDER_PNG")) std::filesystem::copy_file(png, keep, std::filesystem::copy_options::overwrite_existing);
  std::remove(png.c_str());
  out["frame"] = {{"width", 1920}, {"height", 1080}, {"spheres", n}, {"draw_s_first", times[0]},
                  {"draw_s_best_of_3_after", std::min({times[1], times[2], times[3]})}, {"png_write_s", png_s},
                  {"target_s", 2.0}};

  // Animation: the bed of n_anim spheres sliding and vibrating, 1280 x 720, encoded by ffmpeg.
  const int aw = 1280, ah = 720;
  auto anim_renderer = render::make_renderer(aw, ah);
  render::DrawList moving = bed(n_anim, 2);
  std::array<double, 3> alo, ahi;
  moving.bounds(alo, ahi);
  ahi[1] += 0.1;
  const render::Camera acam = render::camera_preset("screen-side", {alo, ahi}, static_cast<double>(aw) / ah);
  const std::string mp4 = (std::filesystem::temp_directory_path() / "bench_render_anim.mp4").string();
  t0 = std::chrono::steady_clock::now();
  {
    render::VideoWriter video(mp4, aw, ah, 25);
    for (int f = 0; f < frames; ++f) {
      for (std::size_t i = 0; i < moving.spheres.size(); ++i) {
        moving.spheres[i].centre[1] += 0.002f;
        moving.spheres[i].centre[2] += 0.001f * std::sin(0.8f * f + 0.01f * static_cast<float>(i));
      }
      video.add(anim_renderer->draw(moving, acam));
    }
    video.finish();
  }
  const double anim_s = seconds_since(t0);
  const auto bytes = std::filesystem::file_size(mp4);
  std::remove(mp4.c_str());
  out["animation"] = {{"width", aw}, {"height", ah}, {"spheres", n_anim}, {"frames", frames}, {"wall_s", anim_s},
                      {"frames_per_s", frames / anim_s}, {"mp4_bytes", bytes},
                      {"what", "draw + pipe to ffmpeg (libx264 veryfast, yuv420p); no snapshot reading"}};
  std::cout << out.dump(1) << "\n";
  return 0;
}
