#pragma once
// A windowed OpenGL 4.5 core context through GLFW, for the interactive viewer. The window
// is GLFW's business; renderers only see a current GlContext.
#include <memory>
#include <string>

#include "gl_context.h"

struct GLFWwindow;

namespace cs::render::gl {

class GlfwContext : public GlContext {
 public:
  // Opens a window of width x height pixels. Throws std::runtime_error with one line (no
  // display, no OpenGL 4.5) suggesting --backend cpu.
  GlfwContext(int width, int height, const std::string& title, bool visible = true);
  ~GlfwContext() override;
  GlfwContext(const GlfwContext&) = delete;
  GlfwContext& operator=(const GlfwContext&) = delete;
  void make_current() override;
  [[nodiscard]] GLFWwindow* window() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace cs::render::gl
