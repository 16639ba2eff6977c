#pragma once
// The renderer interface: draw a DrawList through a Camera into an Image. Backends live behind it; the
// OSMesa backend (Mesa's software rasteriser, no GPU or display) is the one built today. Newer Mesa
// releases dropped OSMesa; an EGL surfaceless backend can implement the same interface (the GL drawing
// itself, render/gl_scene.hpp, only needs a current GL 3.3 core context and a function loader).
#include <memory>
#include <string>

#include "render/camera.hpp"
#include "render/draw_list.hpp"
#include "render/image.hpp"

namespace sievelab::render {

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual Image draw(const DrawList& list, const Camera& camera) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  // The backend and the GL implementation (e.g. "OSMesa: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe").
  virtual std::string description() const = 0;
};

// backend "osmesa". Throws InputError for a non-positive or too large size or an unknown backend, and
// std::runtime_error when no GL 3.3 core context can be made.
std::unique_ptr<Renderer> make_renderer(int width, int height, const std::string& backend = "osmesa");

}  // namespace sievelab::render
