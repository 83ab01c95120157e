#include "program_cache.h"

#include <string>
#include <vector>

#include <cs/core/mapping_table.h>

namespace cs::render::gl {
namespace {

// The pieces every fragment stage starts with (the shading of core and the outputs).
const std::vector<std::string> kFragmentCommon{"gpu_layout.glsl", "shading_params.glsl", "frame_params.glsl", "mapping.glsl",
                                                "shading.glsl", "outputs.glsl", "curvature.glsl"};

// Started, not waited for (GlProgram::start).
std::unique_ptr<GlProgram> build(const ShaderVariant& v, ProgramKind kind) {
  const std::string defines =
      "#define ROWS_PER_LEVEL " + std::to_string(core::kTableRowsPerLevel) + "\n" + variant_defines(v);
  std::vector<std::string> fragment = kFragmentCommon;
  switch (kind) {
    case ProgramKind::Raycast:
      fragment.insert(fragment.end(), {"surfaces.glsl", "volume_sampling.glsl", "iso_volume.glsl", "raycast.frag"});
      return GlProgram::start("raycast", std::vector<std::string>{"fullscreen.vert"}, fragment, defines);
    case ProgramKind::Mesh:
      fragment.push_back("mesh.frag");
      return GlProgram::start("mesh", std::vector<std::string>{"mesh.vert"}, fragment, defines);
    case ProgramKind::Curve:
      fragment.push_back("curve.frag");
      return GlProgram::start(
          "curve", std::vector<std::string>{"gpu_layout.glsl", "frame_params.glsl", "curve.vert"}, fragment, defines);
    case ProgramKind::Volume:
      fragment.insert(fragment.end(), {"volume_sampling.glsl", "volume.frag"});
      return GlProgram::start("volume", std::vector<std::string>{"fullscreen.vert"}, fragment, defines);
  }
  return nullptr;
}

}  // namespace

ProgramCache::Entry& ProgramCache::started(const ShaderVariant& variant, ProgramKind kind) {
  Entry& e = programs_[{variant, kind}];
  if (!e.program) {
    try {
      e.program = build(variant, kind);
      e.delayed_polls = delay_;
    } catch (...) {
      programs_.erase({variant, kind});
      throw;
    }
  }
  return e;
}

const GlProgram& ProgramCache::get(const ShaderVariant& variant, ProgramKind kind) {
  Entry& e = started(variant, kind);
  try {
    e.program->check();
  } catch (...) {
    programs_.erase({variant, kind});  // not kept half made: the next call tries again
    throw;
  }
  e.delayed_polls = 0;
  return *e.program;
}

bool ProgramCache::ready(const ShaderVariant& variant, ProgramKind kind) {
  Entry& e = started(variant, kind);
  if (e.delayed_polls > 0) {
    --e.delayed_polls;
    return false;
  }
  if (!e.program->finished()) return false;
  (void)get(variant, kind);  // its errors, now that waiting costs nothing
  return true;
}

}  // namespace cs::render::gl
