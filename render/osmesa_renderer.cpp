// The OSMesa backend: an offscreen OpenGL 3.3 core context in Mesa's software rasteriser (llvmpipe, which
// runs its fragment work on all cores; LP_NUM_THREADS sets how many), rendering into a buffer in memory.
#include <GL/osmesa.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "render/gl_scene.hpp"
#include "render/renderer.hpp"

namespace sievelab::render {
namespace {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(int width, int height) : width_(width), height_(height) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
    buffer_.resize(static_cast<std::size_t>(width) * height * 4);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(ctx_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
    gl_.load(osmesa_proc);
    description_ = std::string("OSMesa: OpenGL ") + reinterpret_cast<const char*>(gl_.GetString(GL_VERSION)) + ", " +
                   reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
    scene_ = std::make_unique<GlScene>(gl_);
  }
  ~OsmesaRenderer() override {
    scene_.reset();
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  Image draw(const DrawList& list, const Camera& camera) override {
    OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
    Image img = scene_->draw(list, camera, width_, height_);
    return img;
  }
  int width() const override { return width_; }
  int height() const override { return height_; }
  std::string description() const override { return description_; }

 private:
  int width_, height_;
  OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  GlApi gl_;
  std::unique_ptr<GlScene> scene_;
  std::string description_;
};

}  // namespace

std::unique_ptr<Renderer> make_renderer(int width, int height, const std::string& backend) {
  constexpr int kMax = 8192;
  if (width <= 0 || height <= 0 || width > kMax || height > kMax)
    throw InputError("image size " + std::to_string(width) + "x" + std::to_string(height) + " is out of range (1.." +
                     std::to_string(kMax) + " pixels a side)");
  if (backend == "osmesa") return std::make_unique<OsmesaRenderer>(width, height);
  throw InputError("unknown renderer backend '" + backend + "' (built: osmesa)");
}

}  // namespace sievelab::render
