#pragma once
// Draws a DrawList with OpenGL 3.3 core in whatever context is current (any backend): spheres as
// ray-cast impostors, one instanced draw call for all of them (a quad per sphere that covers its
// silhouette exactly; the fragment shader intersects the view ray with the sphere, shades it and writes
// the true depth), triangles and lines with a second program. Then reads the pixels back.
#include "render/camera.hpp"
#include "render/draw_list.hpp"
#include "render/gl_api.hpp"
#include "render/image.hpp"

namespace sievelab::render {

class GlScene {
 public:
  explicit GlScene(const GlApi& gl);  // compiles the programs; throws std::runtime_error with the GL log
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  Image draw(const DrawList& list, const Camera& camera, int width, int height);

 private:
  const GlApi& gl_;
  GLuint sphere_program_ = 0, mesh_program_ = 0;
  GLuint vao_ = 0, quad_vbo_ = 0, instance_vbo_ = 0, mesh_vbo_ = 0;
};

// Column-major 4x4 matrices of the camera (exposed for the tests, which project points themselves).
struct ViewProjection {
  float view[16], proj[16];
};
ViewProjection view_projection(const Camera& camera, const DrawList& list, int width, int height);

}  // namespace sievelab::render
