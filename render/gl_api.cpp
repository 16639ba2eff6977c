#include "render/gl_api.hpp"

#include <stdexcept>
#include <string>

namespace sievelab::render {

void GlApi::load(GetProc get) {
#define SIEVELAB_GL_LOAD(name)                                                                \
  name = reinterpret_cast<decltype(name)>(get("gl" #name));                                   \
  if (!name) throw std::runtime_error("the OpenGL implementation does not provide gl" #name);
  SIEVELAB_GL_FUNCTIONS(SIEVELAB_GL_LOAD)
#undef SIEVELAB_GL_LOAD
}

}  // namespace sievelab::render
