// `sievelab render RUNDIR --frame N --out snap.png` and `--animate out.mp4`: pictures of a run, headless
// (render/: OSMesa, libpng, ffmpeg); `--superellipses FILE.csv` draws 2D superellipses instead.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/io/h5md.hpp"
#include "render/camera.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "render/run_frames.hpp"
#include "render/snapshot_scene.hpp"
#include "render/superellipse_outlines.hpp"
#include "render/video_writer.hpp"

namespace sievelab::cli {

namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string input, out, animate, size = "1920x1080", camera = "auto", color, colormap = "viridis", range,
                                    superellipses;
  long frame = -1, every = 1;
  double fps = 25;
  bool no_box = false;
};

void parse_size(const std::string& s, int& w, int& h) {
  const std::size_t x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(s);
    std::size_t u1 = 0, u2 = 0;
    w = std::stoi(s.substr(0, x), &u1);
    h = std::stoi(s.substr(x + 1), &u2);
    if (u1 != x || u2 != s.size() - x - 1) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    throw InputError("--size: expected WIDTHxHEIGHT in pixels, such as 1920x1080 (got '" + s + "')");
  }
}

std::pair<double, double> parse_range(const std::string& s) {
  const std::size_t c = s.find(',');
  try {
    if (c == std::string::npos) throw std::invalid_argument(s);
    return {std::stod(s.substr(0, c)), std::stod(s.substr(c + 1))};
  } catch (const std::exception&) {
    throw InputError("--range: expected LO,HI (got '" + s + "')");
  }
}

render::Camera make_camera(const std::string& spec, const render::Bounds& b, double aspect, const nlohmann::json& params) {
  if (spec.size() > 5 && spec.substr(spec.size() - 5) == ".toml") return render::load_camera_toml(spec, b, aspect);
  return render::camera_preset(spec == "auto" ? render::scene_camera_preset(params) : spec, b, aspect);
}

render::ColorSpec color_spec(const RenderArgs& a) {
  render::ColorSpec c;
  if (!a.color.empty()) c.by = a.color;
  c.map = a.colormap;
  if (!a.range.empty()) c.range = parse_range(a.range);
  return c;
}

// RUNDIR, or one snapshot file (its run directory, two levels up, gives the walls when it has a summary).
struct Source {
  std::vector<std::string> snapshots;
  nlohmann::json parameters;
};

Source open_source(const RenderArgs& a, bool all_frames) {
  Source s;
  if (fs::is_regular_file(a.input)) {
    s.snapshots = {a.input};
    const fs::path run = fs::path(a.input).parent_path().parent_path();
    if (!run.empty() && fs::exists(run / "summary.json")) s.parameters = render::run_parameters(run.string());
    return s;
  }
  if (!fs::exists(a.input)) throw InputError(a.input + ": no such run directory or snapshot file");
  s.parameters = render::run_parameters(a.input);
  if (all_frames) {
    const std::vector<std::string> all = render::run_snapshots(a.input);
    for (std::size_t i = 0; i < all.size(); i += static_cast<std::size_t>(a.every)) s.snapshots.push_back(all[i]);
  } else {
    s.snapshots = {render::run_snapshot(a.input, a.frame)};
  }
  return s;
}

void print_range(const render::SnapshotDrawing& d, const render::ColorSpec& c) {
  for (const std::string& w : d.warnings) std::cerr << "sievelab render: warning: " << w << "\n";
  if (c.by != "class")
    std::cout << "  colour: " << c.by << " on " << c.map << ", " << d.range.first << " .. " << d.range.second
              << (d.unit.empty() ? "" : " " + d.unit) << "\n";
}

void render_superellipses(const RenderArgs& a, int w, int h) {
  if (a.out.empty()) throw InputError("--superellipses draws one picture: give --out FILE.png");
  render::DrawList list;
  const std::vector<render::Superellipse2D> shapes = render::read_superellipse_csv(a.superellipses);
  const render::Bounds b = render::draw_superellipses(list, shapes, a.color.empty() ? "orientation" : a.color, a.colormap);
  auto renderer = render::make_renderer(w, h);
  render::write_png(a.out, renderer->draw(list, render::superellipse_camera(b, static_cast<double>(w) / h)));
  std::cout << "wrote " << a.out << " (" << shapes.size() << " superellipses, " << w << "x" << h << ")\n";
}

void run_render(const RenderArgs& a) {
  int w = 0, h = 0;
  parse_size(a.size, w, h);
  if (!a.superellipses.empty()) return render_superellipses(a, w, h);
  if (a.input.empty()) throw InputError("give a run directory or a snapshot file (or --superellipses FILE.csv)");
  if (a.out.empty() == a.animate.empty()) throw InputError("give exactly one of --out FILE.png and --animate FILE.mp4");
  const render::ColorSpec color = color_spec(a);
  const double aspect = static_cast<double>(w) / h;

  if (!a.out.empty()) {
    const Source src = open_source(a, false);
    const ParticleFrame f = read_h5md_frame(src.snapshots[0]);
    const render::SnapshotDrawing d = render::draw_snapshot(f, src.parameters, color, !a.no_box);
    const render::Camera cam = make_camera(a.camera, d.particle_bounds, aspect, src.parameters);
    auto renderer = render::make_renderer(w, h);
    const auto t0 = std::chrono::steady_clock::now();
    const render::Image img = renderer->draw(d.list, cam);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    render::write_png(a.out, img);
    std::cout << "wrote " << a.out << ": " << src.snapshots[0] << " (step " << f.step << ", t = " << f.time << " s, "
              << f.size() << " particles), " << w << "x" << h << ", drawn in " << secs << " s (" << renderer->description()
              << ")\n";
    print_range(d, color);
    return;
  }

  if (w % 2 || h % 2) throw InputError("--size " + a.size + ": an H.264 animation (yuv420p) needs even sizes");
  const Source src = open_source(a, true);
  auto renderer = render::make_renderer(w, h);
  render::VideoWriter video(a.animate, w, h, a.fps);
  // One camera for the whole animation, fitted to the particles of the first and the last frame.
  // One colour range too (unless given): the union of the two frames' ranges.
  render::Bounds fit;
  render::ColorSpec fixed = color;
  {
    const render::SnapshotDrawing first = render::draw_snapshot(read_h5md_frame(src.snapshots.front()), nullptr, color, false);
    const render::SnapshotDrawing last = render::draw_snapshot(read_h5md_frame(src.snapshots.back()), nullptr, color, false);
    fit = first.particle_bounds;
    for (int k = 0; k < 3; ++k) {
      fit.lo[k] = std::min(fit.lo[k], last.particle_bounds.lo[k]);
      fit.hi[k] = std::max(fit.hi[k], last.particle_bounds.hi[k]);
    }
    if (fixed.by != "class" && !fixed.range)
      fixed.range = std::make_pair(std::min(first.range.first, last.range.first), std::max(first.range.second, last.range.second));
  }
  const render::Camera camera = make_camera(a.camera, fit, aspect, src.parameters);
  bool first_frame = true;
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = src.snapshots.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleFrame f = read_h5md_frame(src.snapshots[i]);
    const render::SnapshotDrawing d = render::draw_snapshot(f, src.parameters, fixed, !a.no_box);
    if (first_frame) {
      first_frame = false;
      print_range(d, fixed);
    }
    video.add(renderer->draw(d.list, camera));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "\rrender: frame " << i + 1 << "/" << n << " (" << static_cast<double>(i + 1) / secs << " frames/s)"
              << std::flush;
  }
  std::cerr << "\n";
  video.finish();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "wrote " << a.animate << ": " << n << " frames of " << a.input << ", " << w << "x" << h << " at " << a.fps
            << " fps, " << static_cast<double>(n) / secs << " frames rendered per second (" << renderer->description()
            << ")\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Offscreen pictures and animations of a run (OSMesa)");
  cmd->add_option("input", a->input, "run directory, or one snapshot file (.h5)");
  cmd->add_option("--frame", a->frame, "snapshot index in step order (default -1: the last)");
  cmd->add_option("--out", a->out, "PNG file to write");
  cmd->add_option("--animate", a->animate, "MP4 file to write from every snapshot (ffmpeg, libx264, yuv420p)");
  cmd->add_option("--every", a->every, "animate every k-th snapshot")->check(CLI::PositiveNumber);
  cmd->add_option("--fps", a->fps, "frames per second of the animation (25)")->check(CLI::PositiveNumber);
  cmd->add_option("--size", a->size, "WIDTHxHEIGHT in pixels (1920x1080)");
  cmd->add_option("--camera", a->camera, "auto (the scene's: screen-side for decks, bed-cutaway in a cylinder, else packing-box), a preset "
                                         "(packing-box, bed-cutaway, screen-side, top) or a camera TOML file");
  cmd->add_option("--color", a->color,
                  "class (default), speed, radius, height, force, spin, id; superellipses: orientation, contacts");
  cmd->add_option("--colormap", a->colormap, "viridis (default), coolwarm, gray");
  cmd->add_option("--range", a->range, "LO,HI of the coloured field (default: the frame's range; speed from 0)");
  cmd->add_flag("--no-box", a->no_box, "do not draw the domain box");
  cmd->add_option("--superellipses", a->superellipses, "CSV of 2D superellipses (x, y, a, b, eta, theta[, contacts])");
  cmd->callback([a]() { run_render(*a); });
}

}  // namespace sievelab::cli
