// bench's floor: the quad scenario's formulas in the simplest program (glsl/shaders/floor.frag).
#include <epoxy/gl.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include <glm/trigonometric.hpp>

#include "gl_context.h"
#include "gl_program.h"
#include "gl_renderer.h"

namespace cs::render::gl {
namespace {

int floor_mode(core::Pattern p) {
  switch (p) {
    case core::Pattern::None: return 0;
    case core::Pattern::Cycle: return 1;
    case core::Pattern::Hatched: return 2;
    default: break;
  }
  throw std::invalid_argument("the floor shades Phong, cycle or hatched only");
}

void set_mapping(const GlProgram& p, const char* name, const core::MappingFunction& g) {
  glUniform4f(p.uniform(name), static_cast<float>(g.spacing), static_cast<float>(g.profile.width),
              static_cast<float>(g.last_index()), static_cast<float>(g.profile.support()));
}

}  // namespace

std::vector<double> GlRenderer::floor_frame_seconds(const RenderSettings& s, int warmup, int frames) {
  if (auto e = validate(s); !e.empty()) throw std::invalid_argument(e);
  context_->make_current();
  const int mode = floor_mode(s.shading.pattern);
  const GlProgram program("floor", {"fullscreen.vert"}, {"floor.frag"}, "#define FLOOR_MODE " + std::to_string(mode) + "\n");
  GLuint target = 0, fbo = 0, vao = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &target);
  glTextureStorage2D(target, 1, GL_RGBA8, s.width, s.height);
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, target, 0);
  glCreateVertexArrays(1, &vao);

  const geom::CameraFrame frame = geom::camera_frame(s.camera);
  const core::Vec3 light = world_light(s.light, frame);
  const core::ShadingParams& p = s.shading;
  glUseProgram(program.id());
  glUniform2f(program.uniform("size"), static_cast<float>(s.width), static_cast<float>(s.height));
  glUniform1f(program.uniform("aspect"), static_cast<float>(s.width) / static_cast<float>(s.height));
  glUniform1f(program.uniform("tilt"), static_cast<float>(std::tan(glm::radians(20.0))));  // geom::quad_scene's
  glUniform3f(program.uniform("light"), static_cast<float>(light.x), static_cast<float>(light.y),
              static_cast<float>(light.z));
  glUniform3f(program.uniform("up"), static_cast<float>(frame.up.x), static_cast<float>(frame.up.y),
              static_cast<float>(frame.up.z));
  glUniform4f(program.uniform("phong"), static_cast<float>(p.phong.ka), static_cast<float>(p.phong.kd),
              static_cast<float>(p.phong.ks), static_cast<float>(p.phong.ns));
  glUniform3f(program.uniform("phong_colour"), static_cast<float>(p.phong.colour.r), static_cast<float>(p.phong.colour.g),
              static_cast<float>(p.phong.colour.b));
  glUniform4f(program.uniform("cycle"), static_cast<float>(p.cycle.strength), static_cast<float>(p.cycle.lambert_weight),
              static_cast<float>(p.hatch.strength), 0.0f);
  set_mapping(program, "g_c", p.cycle.g);
  set_mapping(program, "g_h", p.hatch.g);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, s.width, s.height);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(vao);

  for (int k = 0; k < warmup; ++k) glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  std::vector<double> seconds;
  for (int k = 0; k < frames; ++k) {
    const auto start = std::chrono::steady_clock::now();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();  // timed to completion, as frame_seconds
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const GLenum error = glGetError();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteVertexArrays(1, &vao);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &target);
  glEnable(GL_DEPTH_TEST);
  if (error != GL_NO_ERROR) throw std::runtime_error("OpenGL error " + std::to_string(error) + " in the floor's frames");
  return seconds;
}

}  // namespace cs::render::gl
