#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "gl/glfw_context.h"

namespace cs::render::gl {
namespace {

TEST(GlfwContext, WithoutADisplayFailsInOneLineSuggestingTheCpuBackend) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  try {
    GlfwContext context(64, 64, "test", false);
    FAIL() << "a window opened without a display";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("use --backend cpu"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cs::render::gl
