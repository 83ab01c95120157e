#pragma once
// The structure of a frame's shading that a program is compiled for: which pattern, base,
// profiles, evaluation, anti-aliasing, silhouettes and outputs it has. Each variant is its
// own program, with everything it does not use left out at compile time (a Phong program
// has no mapping function); the values (colours, widths, spacings) stay in the parameter
// blocks, so one program serves every value. No GL here: the gl backend and the ParaView
// replacements share it.
#include <string>

#include <cs/core/shading_params.h>

#include "gpu_layout.h"  // generated at build time: GpuPatternLock

namespace cs::render::gl {

struct ShaderVariant {
  core::Pattern pattern = core::Pattern::None;
  core::Base base = core::Base::Phong;
  bool highlights = false;
  bool silhouettes = false;
  bool arccos = false;  // the cycle argument by arccos (Eq. 3) or its cheap form
  core::HatchCombine hatch_combine = core::HatchCombine::Modulate;
  core::ProfileKind profile_c = core::ProfileKind::Hat, profile_h = core::ProfileKind::Hat;
  // Whether g_c and g_h have weight and colour lists (summed directly; else all 1 and white).
  bool weights_c = false, colours_c = false, weights_h = false, colours_h = false;
  bool lut = false;                 // g looked up in its table (else summed directly)
  bool aa = false;                  // pattern anti-aliasing
  bool locked_silhouettes = false;  // patterns locked: the camera's silhouettes drawn apart
  bool aovs = false;                // the AOV attachments written
  bool analysis = false;            // the analyses' attachment written (implies aovs)
  // The frame's structure (frame_params.glsl): the camera's projection, and how the
  // patterns' view is taken (PatternFrame::Lock).
  bool orthographic = false;
  GpuPatternLock pattern_lock = GpuPatternLock::none;
  bool flat_normals = false;  // meshes: the normal from the position's screen derivatives

  auto operator<=>(const ShaderVariant&) const = default;
  // What the shaders need to evaluate: the cycle's g, the hatching's g.
  [[nodiscard]] bool needs_cycle() const { return pattern != core::Pattern::None || aovs; }
  [[nodiscard]] bool needs_hatch() const { return pattern == core::Pattern::Hatched || aovs; }
};

// The variant for shading `p` (silhouettes as given: pattern_shading's). Whatever the shaders
// would not read is set to its default, so that settings differing only there share a
// program.
[[nodiscard]] ShaderVariant shader_variant(const core::ShadingParams& p, bool lut, bool aa, bool locked_silhouettes,
                                           bool aovs, bool analysis);

// The #defines that select the variant in the shaders (CS_PATTERN, CS_BASE, CS_EVAL, ...,
// CS_ORTHOGRAPHIC, CS_PATTERN_LOCK, CS_FLAT_NORMALS).
[[nodiscard]] std::string variant_defines(const ShaderVariant& v);

// A short name for logs and benchmarks: "cycle phong lut aa", "none phong".
[[nodiscard]] std::string variant_name(const ShaderVariant& v);

}  // namespace cs::render::gl
