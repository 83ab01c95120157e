#pragma once
// The linked programs by shader variant (glsl/shader_variant.h) and kind, each compiled
// the first time it is asked for and kept for the renderer's life. Needs a current context.
// Where the driver compiles in parallel (GL_KHR_parallel_shader_compile), ready() starts a
// program without waiting for it, so that a frame can be drawn with another meanwhile.
#include <cstddef>
#include <map>
#include <memory>
#include <utility>

#include "../glsl/shader_variant.h"
#include "gl_program.h"

namespace cs::render::gl {

// What a program draws: analytic surfaces (a full-screen pass), meshes, curves, volumes.
enum class ProgramKind { Raycast, Mesh, Curve, Volume };

class ProgramCache {
 public:
  // The program of `kind` for `variant`; throws std::runtime_error on a compile or link error.
  const GlProgram& get(const ShaderVariant& variant, ProgramKind kind);
  // Whether get() would return at once: starts the program if it is not yet (without
  // waiting), and checks it once the driver is done (throwing as get() does).
  [[nodiscard]] bool ready(const ShaderVariant& variant, ProgramKind kind);
  // For tests on drivers that compile before returning (llvmpipe): each program started
  // from now on reports not ready to its first `polls` calls of ready().
  void delay_for_testing(int polls) { delay_ = polls; }
  // How many programs were started so far (linked, or linking where the driver compiles in parallel).
  [[nodiscard]] std::size_t built() const { return programs_.size(); }

 private:
  struct Entry {
    std::unique_ptr<GlProgram> program;
    int delayed_polls = 0;
  };
  Entry& started(const ShaderVariant& variant, ProgramKind kind);
  std::map<std::pair<ShaderVariant, ProgramKind>, Entry> programs_;
  int delay_ = 0;
};

}  // namespace cs::render::gl
