#pragma once
// An OpenGL 4.5 core context, made current on the calling thread. How it was made (EGL
// headless, GLFW window) is the subclass's business; rendering code only needs one current.
// GL, EGL and GLFW headers stay inside src/render/gl/.
#include <memory>
#include <string>

namespace cs::render::gl {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  // GL_RENDERER and GL_VERSION of the context.
  [[nodiscard]] std::string renderer() const;
  [[nodiscard]] std::string version() const;
};

// A headless context through EGL: the device platform where a GPU driver offers one, else
// Mesa's surfaceless platform (llvmpipe). Throws std::runtime_error with one line saying
// what is missing (no EGL, no OpenGL 4.5) and suggesting --backend cpu.
[[nodiscard]] std::unique_ptr<GlContext> create_headless_context();

}  // namespace cs::render::gl
