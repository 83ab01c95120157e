#pragma once
// The linked programs by shader variant (glsl/shader_variant.h) and kind, each compiled
// the first time it is asked for and kept for the renderer's life. Needs a current context.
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
  // How many programs were compiled and linked so far.
  [[nodiscard]] std::size_t built() const { return programs_.size(); }

 private:
  std::map<std::pair<ShaderVariant, ProgramKind>, std::unique_ptr<GlProgram>> programs_;
};

}  // namespace cs::render::gl
