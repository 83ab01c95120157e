#include "program_cache.h"

#include <string>
#include <vector>

#include <cs/core/mapping_table.h>

namespace cs::render::gl {
namespace {

// The pieces every fragment stage starts with (the shading of core and the outputs).
const std::vector<std::string> kFragmentCommon{"gpu_layout.glsl", "shading_params.glsl", "frame_params.glsl", "mapping.glsl",
                                                "shading.glsl", "outputs.glsl", "curvature.glsl"};

std::unique_ptr<GlProgram> build(const ShaderVariant& v, ProgramKind kind) {
  const std::string defines =
      "#define ROWS_PER_LEVEL " + std::to_string(core::kTableRowsPerLevel) + "\n" + variant_defines(v);
  std::vector<std::string> fragment = kFragmentCommon;
  switch (kind) {
    case ProgramKind::Raycast:
      fragment.insert(fragment.end(), {"surfaces.glsl", "volume_sampling.glsl", "iso_volume.glsl", "raycast.frag"});
      return std::make_unique<GlProgram>("raycast", std::vector<std::string>{"fullscreen.vert"}, fragment, defines);
    case ProgramKind::Mesh:
      fragment.push_back("mesh.frag");
      return std::make_unique<GlProgram>("mesh", std::vector<std::string>{"mesh.vert"}, fragment, defines);
    case ProgramKind::Curve:
      fragment.push_back("curve.frag");
      return std::make_unique<GlProgram>(
          "curve", std::vector<std::string>{"gpu_layout.glsl", "frame_params.glsl", "curve.vert"}, fragment, defines);
    case ProgramKind::Volume:
      fragment.insert(fragment.end(), {"volume_sampling.glsl", "volume.frag"});
      return std::make_unique<GlProgram>("volume", std::vector<std::string>{"fullscreen.vert"}, fragment, defines);
  }
  return nullptr;
}

}  // namespace

const GlProgram& ProgramCache::get(const ShaderVariant& variant, ProgramKind kind) {
  std::unique_ptr<GlProgram>& p = programs_[{variant, kind}];
  if (!p) {
    try {
      p = build(variant, kind);
    } catch (...) {
      programs_.erase({variant, kind});  // not kept half made: the next call tries again
      throw;
    }
  }
  return *p;
}

}  // namespace cs::render::gl
