#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <stdexcept>
#include <vector>

#include "gl_context.h"

namespace cs::render::gl {

std::string GlContext::renderer() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "?";
}

std::string GlContext::version() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s ? s : "?";
}

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("OpenGL backend unavailable: " + what + " (use --backend cpu)");
}

class EglContext : public GlContext {
 public:
  EglContext() {
    if (!epoxy_has_egl()) fail("no EGL library");
    display_ = open_display();
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize failed");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL has no desktop OpenGL");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    const bool no_config = epoxy_has_egl_extension(display_, "EGL_KHR_no_config_context");
    if (!no_config && (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count == 0))
      fail("no EGL config for desktop OpenGL");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, no_config ? EGL_NO_CONFIG_KHR : config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) fail("no OpenGL 4.5 core context (the driver offers less)");
    make_current();
  }
  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }
  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("eglMakeCurrent without a surface failed");
  }

 private:
  // A GPU through EGL_EXT_platform_device where one is listed, else Mesa's surfaceless
  // platform, else the default display.
  static EGLDisplay open_display() {
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
      EGLint n = 0;
      std::vector<EGLDeviceEXT> devices(8);
      if (eglQueryDevicesEXT(static_cast<EGLint>(devices.size()), devices.data(), &n))
        for (EGLint i = 0; i < n; ++i) {
          EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          EGLint major = 0, minor = 0;
          if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) {
            const char* exts = eglQueryString(d, EGL_EXTENSIONS);
            // Mesa lists a software device too; prefer the surfaceless platform for it.
            if (exts && std::string(exts).find("EGL_MESA_device_software") == std::string::npos) return d;
            eglTerminate(d);
          }
        }
    }
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d != EGL_NO_DISPLAY) return d;
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d == EGL_NO_DISPLAY) fail("no EGL display");
    return d;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_headless_context() { return std::make_unique<EglContext>(); }

}  // namespace cs::render::gl
