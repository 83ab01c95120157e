#include "shader_variant.h"

namespace cs::render::gl {
namespace {

std::string define(const char* name, int value) { return "#define " + std::string(name) + " " + std::to_string(value) + "\n"; }
int as_int(bool b) { return b ? 1 : 0; }
template <class E>
int as_int(E e) {
  return static_cast<int>(e);
}

const char* pattern_name(core::Pattern p) {
  switch (p) {
    case core::Pattern::None: return "none";
    case core::Pattern::Cycle: return "cycle";
    case core::Pattern::Hatched: return "hatched";
    case core::Pattern::Zebra: return "zebra";
    case core::Pattern::Isophotes: return "isophotes";
    case core::Pattern::HighlightLines: return "highlight-lines";
  }
  return "?";
}

const char* profile_name(core::ProfileKind k) {
  switch (k) {
    case core::ProfileKind::Hat: return "hat";
    case core::ProfileKind::Box: return "box";
    case core::ProfileKind::Gauss: return "gauss";
    case core::ProfileKind::Ramp: return "ramp";
  }
  return "?";
}

}  // namespace

ShaderVariant shader_variant(const core::ShadingParams& p, bool lut, bool aa, bool locked_silhouettes, bool aovs,
                             bool analysis) {
  ShaderVariant v;
  v.pattern = p.pattern;
  v.base = p.base;
  v.highlights = p.highlights;
  v.silhouettes = p.silhouette.enabled;
  v.locked_silhouettes = locked_silhouettes;
  v.analysis = analysis;
  v.aovs = aovs || analysis;
  if (v.needs_cycle()) {
    v.lut = lut;
    v.aa = aa;
    v.arccos = p.cycle.arccos;
    // g_c's prototype is summed directly, and ends the hatching's fade (shading.glsl).
    if (!lut || v.needs_hatch()) v.profile_c = p.cycle.g.profile.kind;
    if (!lut) v.weights_c = !p.cycle.g.weights.empty(), v.colours_c = !p.cycle.g.colours.empty();
  }
  if (v.needs_hatch() && !lut) {
    v.profile_h = p.hatch.g.profile.kind;
    v.weights_h = !p.hatch.g.weights.empty(), v.colours_h = !p.hatch.g.colours.empty();
  }
  if (v.pattern == core::Pattern::Hatched) v.hatch_combine = p.hatch.combine;
  return v;
}

std::string variant_defines(const ShaderVariant& v) {
  return define("CS_PATTERN", as_int(v.pattern)) + define("CS_BASE", as_int(v.base)) +
         define("CS_HIGHLIGHTS", as_int(v.highlights)) + define("CS_SILHOUETTES", as_int(v.silhouettes)) +
         define("CS_ARCCOS", as_int(v.arccos)) +
         define("CS_HATCH_COMBINE", v.hatch_combine == core::HatchCombine::Modulate ? 0 : 1) +
         define("CS_PROFILE_C", as_int(v.profile_c)) + define("CS_PROFILE_H", as_int(v.profile_h)) +
         define("CS_HAS_WEIGHTS_C", as_int(v.weights_c)) + define("CS_HAS_COLOURS_C", as_int(v.colours_c)) +
         define("CS_HAS_WEIGHTS_H", as_int(v.weights_h)) + define("CS_HAS_COLOURS_H", as_int(v.colours_h)) +
         define("CS_EVAL", as_int(v.lut)) + define("CS_AA", as_int(v.aa)) +
         define("CS_LOCKED_SILHOUETTES", as_int(v.locked_silhouettes)) + define("CS_AOVS", as_int(v.aovs)) +
         define("CS_ANALYSIS", as_int(v.analysis)) + define("CS_ORTHOGRAPHIC", as_int(v.orthographic)) +
         define("CS_PATTERN_LOCK", as_int(v.pattern_lock)) + define("CS_FLAT_NORMALS", as_int(v.flat_normals));
}

std::string variant_name(const ShaderVariant& v) {
  std::string s = pattern_name(v.pattern);
  s += v.base == core::Base::Phong ? " phong" : v.base == core::Base::CoolWarm ? " cool-warm" : " no-base";
  if (v.highlights) s += " highlights";
  if (v.silhouettes) s += " silhouettes";
  if (v.needs_cycle()) {
    s += v.lut ? " lut" : " direct";
    if (v.arccos) s += " arccos";
    s += std::string(" ") + profile_name(v.profile_c);
    if (v.needs_hatch()) s += std::string("/") + profile_name(v.profile_h);
    if (v.weights_c || v.weights_h) s += " weights";
    if (v.colours_c || v.colours_h) s += " colours";
  }
  if (v.pattern == core::Pattern::Hatched) s += v.hatch_combine == core::HatchCombine::Modulate ? " modulate" : " add";
  if (v.aa) s += " aa";
  if (v.locked_silhouettes) s += " locked";
  if (v.analysis) s += " analysis";
  else if (v.aovs) s += " aovs";
  if (v.orthographic) s += " orthographic";
  if (v.pattern_lock == GpuPatternLock::perspective) s += " lock-perspective";
  if (v.pattern_lock == GpuPatternLock::orthographic) s += " lock-orthographic";
  if (v.flat_normals) s += " flat";
  return s;
}

}  // namespace cs::render::gl
