#include <stdexcept>

#include "cpu/cpu_renderer.h"
#include "cs/render/renderer.h"
#if CS_HAVE_GL
#include "gl/gl_renderer.h"
#endif

namespace cs::render {

std::vector<std::string> backend_names() {
#if CS_HAVE_GL
  return {"cpu", "gl", "auto"};
#else
  return {"cpu", "auto"};
#endif
}

std::unique_ptr<Renderer> make_renderer(const std::string& backend, std::string* note) {
  if (backend == "cpu") return std::make_unique<CpuRenderer>();
#if CS_HAVE_GL
  if (backend == "gl") return std::make_unique<gl::GlRenderer>();
  if (backend == "auto") {
    try {
      return std::make_unique<gl::GlRenderer>();
    } catch (const std::runtime_error& e) {
      if (note) *note = std::string(e.what()) + "; using the CPU renderer";
      return std::make_unique<CpuRenderer>();
    }
  }
#else
  if (backend == "auto") {
    if (note) *note = "this build has no OpenGL backend; using the CPU renderer";
    return std::make_unique<CpuRenderer>();
  }
  if (backend == "gl") throw std::runtime_error("this build has no OpenGL backend (use --backend cpu)");
#endif
  std::string known;
  for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown backend '" + backend + "' (available: " + known + ")");
}

}  // namespace cs::render
