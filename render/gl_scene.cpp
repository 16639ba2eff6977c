#include "render/gl_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sievelab::render {
namespace {

const char* kSphereVertex = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 sphere;   // world centre, radius
layout(location = 2) in vec3 color;
uniform mat4 view;
uniform mat4 proj;
uniform int ortho;
uniform int use_cut;
uniform vec4 cut;                      // removed: dot(cut.xyz, x) + cut.w > 0 (world)
out vec3 v_pos;
flat out vec3 v_centre;
flat out float v_radius;
flat out vec3 v_color;
void main() {
  vec3 c = (view * vec4(sphere.xyz, 1.0)).xyz;
  float r = sphere.w;
  v_centre = c;
  v_radius = r;
  v_color = color;
  v_pos = c;
  if (use_cut == 1 && dot(cut.xyz, sphere.xyz) + cut.w > 0.0) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  vec3 p;
  if (ortho == 1) {
    p = c + vec3(corner * r, r);       // in front of the sphere, facing the camera
  } else {
    float d = length(c);
    if (d <= r * 1.0001) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
    vec3 w = c / d;
    vec3 u = normalize(cross(w, abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 v = cross(u, w);
    // The silhouette cone (half-angle asin(r/d)) cuts the plane through the centre normal to w in a
    // circle of radius r d / sqrt(d^2 - r^2): the quad circumscribes it.
    float s = r * d / sqrt(d * d - r * r);
    p = c + s * (corner.x * u + corner.y * v);
  }
  v_pos = p;
  gl_Position = proj * vec4(p, 1.0);
}
)";

const char* kSphereFragment = R"(#version 330 core
in vec3 v_pos;
flat in vec3 v_centre;
flat in float v_radius;
flat in vec3 v_color;
uniform mat4 proj;
uniform int ortho;
uniform vec3 light;                    // view space, unit
out vec4 frag;
void main() {
  vec3 ro = ortho == 1 ? vec3(v_pos.xy, 0.0) : vec3(0.0);
  vec3 rd = ortho == 1 ? vec3(0.0, 0.0, -1.0) : normalize(v_pos);
  vec3 oc = ro - v_centre;
  float b = dot(oc, rd);
  float h = b * b - (dot(oc, oc) - v_radius * v_radius);
  if (h < 0.0) discard;
  vec3 hit = ro + (-b - sqrt(h)) * rd;
  vec3 n = (hit - v_centre) / v_radius;
  float diffuse = max(dot(n, light), 0.0);
  float spec = pow(max(dot(reflect(-light, n), -rd), 0.0), 40.0);
  frag = vec4(v_color * (0.28 + 0.72 * diffuse) + vec3(0.22 * spec), 1.0);
  vec4 clip = proj * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;
}
)";

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
uniform mat4 view;
uniform mat4 proj;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
void main() {
  v_world = position;
  v_normal = mat3(view) * normal;
  v_color = color;
  gl_Position = proj * view * vec4(position, 1.0);
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
uniform int use_cut;
uniform vec4 cut;
uniform vec3 light;
out vec4 frag;
void main() {
  if (use_cut == 1 && dot(cut.xyz, v_world) + cut.w > 0.0) discard;
  float l = length(v_normal);
  float shade = l > 0.0 ? 0.45 + 0.55 * abs(dot(v_normal / l, light)) : 1.0;
  frag = vec4(v_color * shade, 1.0);
}
)";

GLuint compile(const GlApi& gl, GLenum type, const char* source, const char* what) {
  const GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &source, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    gl.DeleteShader(s);
    throw std::runtime_error(std::string("cannot compile the ") + what + " shader: " + log);
  }
  return s;
}

GLuint link(const GlApi& gl, const char* vs, const char* fs, const char* what) {
  const GLuint v = compile(gl, GL_VERTEX_SHADER, vs, what);
  const GLuint f = compile(gl, GL_FRAGMENT_SHADER, fs, what);
  const GLuint p = gl.CreateProgram();
  gl.AttachShader(p, v);
  gl.AttachShader(p, f);
  gl.LinkProgram(p);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
    gl.DeleteProgram(p);
    throw std::runtime_error(std::string("cannot link the ") + what + " program: " + log);
  }
  return p;
}

using V3 = std::array<double, 3>;
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V3 normalized(const V3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

void set_uniforms(const GlApi& gl, GLuint program, const ViewProjection& vp, const Camera& cam) {
  gl.UseProgram(program);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "view"), 1, GL_FALSE, vp.view);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, "proj"), 1, GL_FALSE, vp.proj);
  gl.Uniform1i(gl.GetUniformLocation(program, "ortho"), cam.orthographic ? 1 : 0);
  gl.Uniform1i(gl.GetUniformLocation(program, "use_cut"), cam.cut ? 1 : 0);
  if (cam.cut) {
    const V3 n = normalized(cam.cut->normal);
    gl.Uniform4f(gl.GetUniformLocation(program, "cut"), static_cast<float>(n[0]), static_cast<float>(n[1]),
                 static_cast<float>(n[2]), static_cast<float>(-dot(n, cam.cut->point)));
  }
  const V3 light = normalized({0.35, 0.55, 1.0});  // view space: from the upper left, behind the viewer
  gl.Uniform3f(gl.GetUniformLocation(program, "light"), static_cast<float>(light[0]), static_cast<float>(light[1]),
               static_cast<float>(light[2]));
}

}  // namespace

void DrawList::bounds(std::array<double, 3>& lo, std::array<double, 3>& hi) const {
  lo = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  for (const SphereItem& s : spheres)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], static_cast<double>(s.centre[a] - s.radius));
      hi[a] = std::max(hi[a], static_cast<double>(s.centre[a] + s.radius));
    }
  for (const std::vector<Vertex>* vs : {&triangles, &lines})
    for (const Vertex& v : *vs)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], static_cast<double>(v.position[a]));
        hi[a] = std::max(hi[a], static_cast<double>(v.position[a]));
      }
  if (lo[0] > hi[0]) lo = hi = {0, 0, 0};
}

ViewProjection view_projection(const Camera& cam, const DrawList& list, int width, int height) {
  const V3 f = normalized(sub(cam.target, cam.eye));
  const V3 s = normalized(cross(f, cam.up));
  const V3 u = cross(s, f);
  ViewProjection vp{};
  // lookAt (column-major): rows s, u, -f; translation -R eye.
  const double rows[3][3] = {{s[0], s[1], s[2]}, {u[0], u[1], u[2]}, {-f[0], -f[1], -f[2]}};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) vp.view[c * 4 + r] = static_cast<float>(rows[r][c]);
    vp.view[12 + r] = static_cast<float>(-(rows[r][0] * cam.eye[0] + rows[r][1] * cam.eye[1] + rows[r][2] * cam.eye[2]));
  }
  vp.view[15] = 1;
  // Depth range from the corners of the scene's box along the view direction.
  std::array<double, 3> lo, hi;
  list.bounds(lo, hi);
  double dmin = 1e300, dmax = -1e300;
  for (int i = 0; i < 8; ++i) {
    const V3 corner{(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]};
    const double d = dot(sub(corner, cam.eye), f);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  const double span = std::max(dmax - dmin, 1e-9);
  double zfar = dmax + 0.02 * span, znear = dmin - 0.02 * span;
  const double aspect = static_cast<double>(width) / height;
  std::fill(std::begin(vp.proj), std::end(vp.proj), 0.0f);
  if (cam.orthographic) {
    const double top = 0.5 * cam.ortho_height, right = top * aspect;
    vp.proj[0] = static_cast<float>(1 / right);
    vp.proj[5] = static_cast<float>(1 / top);
    vp.proj[10] = static_cast<float>(-2 / (zfar - znear));
    vp.proj[14] = static_cast<float>(-(zfar + znear) / (zfar - znear));
    vp.proj[15] = 1;
  } else {
    znear = std::max(znear, zfar * 1e-4);
    const double t = 1 / std::tan(0.5 * cam.fov_deg * M_PI / 180);
    vp.proj[0] = static_cast<float>(t / aspect);
    vp.proj[5] = static_cast<float>(t);
    vp.proj[10] = static_cast<float>(-(zfar + znear) / (zfar - znear));
    vp.proj[11] = -1;
    vp.proj[14] = static_cast<float>(-2 * zfar * znear / (zfar - znear));
  }
  return vp;
}

GlScene::GlScene(const GlApi& gl) : gl_(gl) {
  sphere_program_ = link(gl, kSphereVertex, kSphereFragment, "sphere impostor");
  mesh_program_ = link(gl, kMeshVertex, kMeshFragment, "mesh");
  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &quad_vbo_);
  gl.GenBuffers(1, &instance_vbo_);
  gl.GenBuffers(1, &mesh_vbo_);
  const float quad[8] = {-1, -1, 1, -1, -1, 1, 1, 1};
  gl.BindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
}

GlScene::~GlScene() {
  gl_.DeleteBuffers(1, &quad_vbo_);
  gl_.DeleteBuffers(1, &instance_vbo_);
  gl_.DeleteBuffers(1, &mesh_vbo_);
  gl_.DeleteVertexArrays(1, &vao_);
  gl_.DeleteProgram(sphere_program_);
  gl_.DeleteProgram(mesh_program_);
}

Image GlScene::draw(const DrawList& list, const Camera& cam, int width, int height) {
  const GlApi& gl = gl_;
  const ViewProjection vp = view_projection(cam, list, width, height);
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(list.background[0], list.background[1], list.background[2], 1.0f);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.BindVertexArray(vao_);

  if (!list.spheres.empty()) {
    static_assert(sizeof(SphereItem) == 7 * sizeof(float), "sphere instances are 7 packed floats");
    set_uniforms(gl, sphere_program_, vp, cam);
    gl.Disable(GL_CULL_FACE);
    gl.BindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.VertexAttribDivisor(0, 0);
    gl.BindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.spheres.size() * sizeof(SphereItem)), list.spheres.data(),
                  GL_STREAM_DRAW);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(SphereItem), nullptr);
    gl.VertexAttribDivisor(1, 1);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(SphereItem), reinterpret_cast<void*>(4 * sizeof(float)));
    gl.VertexAttribDivisor(2, 1);
    gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(list.spheres.size()));  // one call for all
    gl.VertexAttribDivisor(1, 0);
    gl.VertexAttribDivisor(2, 0);
  }
  const auto draw_vertices = [&](const std::vector<Vertex>& v, GLenum mode) {
    if (v.empty()) return;
    static_assert(sizeof(Vertex) == 9 * sizeof(float), "vertices are 9 packed floats");
    set_uniforms(gl, mesh_program_, vp, cam);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
    for (GLuint i = 0; i < 3; ++i) {
      gl.EnableVertexAttribArray(i);
      gl.VertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(i * 3 * sizeof(float)));
    }
    gl.DrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  };
  if (list.cull_back_faces) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
  }
  draw_vertices(list.triangles, GL_TRIANGLES);
  gl.Disable(GL_CULL_FACE);
  draw_vertices(list.lines, GL_LINES);

  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  std::vector<std::uint8_t> raw(img.rgb.size());
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  if (const GLenum e = gl.GetError(); e != GL_NO_ERROR)
    throw std::runtime_error("OpenGL error " + std::to_string(e) + " while drawing");
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)  // GL rows start at the bottom
    std::memcpy(img.rgb.data() + static_cast<std::size_t>(y) * row, raw.data() + static_cast<std::size_t>(height - 1 - y) * row, row);
  return img;
}

}  // namespace sievelab::render
