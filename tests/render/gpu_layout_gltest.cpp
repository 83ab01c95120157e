// The parameter blocks' one description (src/render/glsl/gpu_layout.txt) against the GL
// driver: every field's offset as the generator computed it by std140's rules is where the
// driver put it. (The C++ structs' sizes and offsets are the generated static_asserts'.)
#include <gtest/gtest.h>

#include <string>

#include "gl/gl_context.h"
#include "gl/gl_program.h"
#include "gl/gpu_params.h"
#include "glsl/shader_variant.h"

namespace cs::render::gl {
namespace {

TEST(GpuLayout, EveryFieldIsWhereTheDriverPutsIt) {
  const auto context = create_headless_context();
  const GlProgram probe("layout probe", {"fullscreen.vert"},
                        {"gpu_layout.glsl", "shading_params.glsl", "frame_params.glsl", "layout_probe.frag"},
                        variant_defines(ShaderVariant{}));  // frame_params.glsl reads the variant's projection
  int checked = 0;
  for (const auto& [prefix, fields] : {std::pair<std::string, const GpuField*>{"P.", kShadingParamsFields},
                                      {"F.", kFrameParamsFields}}) {
    const std::size_t count = prefix == "P." ? std::size(kShadingParamsFields) : std::size(kFrameParamsFields);
    for (std::size_t i = 0; i < count; ++i) {
      const std::string name = prefix + fields[i].name;
      EXPECT_EQ(probe.block_offset(name.c_str()), static_cast<long>(fields[i].offset)) << name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 43 + 16);  // ShadingParams' scalars (its two mappings' included) and FrameParams'
  EXPECT_EQ(probe.block_offset("P.no_such_field"), -1);  // the query can fail
}

}  // namespace
}  // namespace cs::render::gl
