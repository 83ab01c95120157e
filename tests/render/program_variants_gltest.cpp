// The shader variants (src/render/glsl/shader_variant.h) on the GL driver: what a variant
// does not use is not in its program, and a renderer builds one program per variant and
// kind it draws, whatever the values. (Their images: gl_parity_gltest.cpp.)
#include <gtest/gtest.h>

#include <cstdio>

#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/triangle_mesh.h>

#include "gl/gl_context.h"
#include "gl/gl_renderer.h"
#include "gl/program_cache.h"

namespace cs::render::gl {
namespace {

ShaderVariant variant(const std::string& preset, bool lut, bool aa = false) {
  return shader_variant(*core::preset(preset), lut, aa, false, false, false);
}

// Whether the program reads sampler `name` (the driver drops what the code never reaches).
bool reads(const GlProgram& p, const char* name) { return p.uniform(name) >= 0; }

TEST(ProgramVariants, AnUnusedFeatureHasNoCodeInTheProgram) {
  const auto context = create_headless_context();
  ProgramCache cache;
  // Phong: no mapping function at all, neither its table nor its lists.
  const GlProgram& phong = cache.get(variant("phong", false), ProgramKind::Mesh);
  EXPECT_FALSE(reads(phong, "lists"));
  EXPECT_FALSE(reads(phong, "cycle_lut"));
  EXPECT_FALSE(reads(phong, "hatch_lut"));
  // Cycle shading summed directly: no table, and the lists only where g has some (the
  // default's maxima are all white and of weight 1; fig8b's are coloured).
  const GlProgram& direct = cache.get(variant("default", false), ProgramKind::Mesh);
  EXPECT_FALSE(reads(direct, "lists"));
  EXPECT_FALSE(reads(direct, "cycle_lut"));
  EXPECT_FALSE(reads(direct, "hatch_lut"));
  const GlProgram& coloured = cache.get(variant("fig8b", false), ProgramKind::Mesh);
  EXPECT_TRUE(reads(coloured, "lists"));
  EXPECT_FALSE(reads(coloured, "cycle_lut"));
  // Looked up: the table, no lists.
  const GlProgram& lut = cache.get(variant("fig8b", true), ProgramKind::Mesh);
  EXPECT_FALSE(reads(lut, "lists"));
  EXPECT_TRUE(reads(lut, "cycle_lut"));
  EXPECT_FALSE(reads(lut, "hatch_lut"));
  // Hatched: both tables.
  const GlProgram& hatched = cache.get(variant("hatched", true), ProgramKind::Mesh);
  EXPECT_TRUE(reads(hatched, "cycle_lut"));
  EXPECT_TRUE(reads(hatched, "hatch_lut"));
  // Anti-aliasing adds its levels' code, which the program without it does not carry.
  const GlProgram& direct_aa = cache.get(variant("default", false, true), ProgramKind::Mesh);
  const long sizes[] = {phong.stored_bytes(), direct.stored_bytes(), direct_aa.stored_bytes()};
  std::printf("stored program sizes: phong %ld, cycle direct %ld, cycle direct with AA %ld bytes\n", sizes[0],
              sizes[1], sizes[2]);
  if (sizes[0] > 0) {  // a driver may store no binaries (GL_NUM_PROGRAM_BINARY_FORMATS 0)
    EXPECT_LT(sizes[0], sizes[1]);
    EXPECT_LT(sizes[1], sizes[2]);
  }
  EXPECT_EQ(cache.built(), 6u);
}

TEST(ProgramVariants, SettingsThatAProgramDoesNotReadShareIt) {
  // Phong reads no mapping function: its table, profile and anti-aliasing do not matter.
  core::ShadingParams phong = *core::preset("phong");
  const ShaderVariant plain = shader_variant(phong, false, false, false, false, false);
  phong.cycle.g.profile.kind = core::ProfileKind::Box;
  phong.hatch.combine = core::HatchCombine::Add;
  EXPECT_EQ(shader_variant(phong, true, true, false, false, false), plain);
  // Cycle shading with its table: g_h's profile is never read; g_c's is read by the sum only.
  core::ShadingParams cycle = *core::preset("default");
  const ShaderVariant lut = shader_variant(cycle, true, false, false, false, false);
  cycle.hatch.g.profile.kind = core::ProfileKind::Ramp;
  cycle.cycle.g.profile.kind = core::ProfileKind::Box;
  EXPECT_EQ(shader_variant(cycle, true, false, false, false, false), lut);
  EXPECT_NE(shader_variant(cycle, false, false, false, false, false),
            shader_variant(*core::preset("default"), false, false, false, false, false));
  // Analyses write the AOVs' attachments too.
  EXPECT_TRUE(shader_variant(cycle, false, false, false, false, true).aovs);
  EXPECT_EQ(variant_name(shader_variant(*core::preset("hatched"), true, true, false, false, false)).substr(0, 14),
            "hatched phong ");
}

TEST(ProgramVariants, ARendererBuildsOneProgramPerVariantItDraws) {
  GlRenderer gl;
  const geom::Scene sphere = *geom::builtin_scene("sphere");  // analytic: the ray-casting program
  RenderSettings s;
  s.width = 40, s.height = 30;
  s.camera = sphere.camera;
  s.shading = *core::preset("phong");
  // One program is built at start-up (a mesh program: shader errors show there).
  EXPECT_EQ(gl.programs_built(), 1u);
  const auto built_after = [&](const RenderSettings& settings) {
    (void)gl.render(sphere, settings);
    return gl.programs_built() - 1;
  };
  EXPECT_EQ(built_after(s), 1u);
  EXPECT_EQ(built_after(s), 1u);
  s.shading.phong.colour = {0.2, 0.5, 0.9};  // values: the same program
  s.shading.phong.ns = 80;
  EXPECT_EQ(built_after(s), 1u);
  s.eval = core::Eval::Lut;  // nothing Phong reads
  EXPECT_EQ(built_after(s), 1u);
  s.shading = *core::preset("default");
  EXPECT_EQ(built_after(s), 2u);
  s.shading.cycle.g.spacing *= 2;
  s.shading.cycle.g.profile.width *= 1.5;
  EXPECT_EQ(built_after(s), 2u);
  s.aovs = {Aov::SC};
  EXPECT_EQ(built_after(s), 3u);
  s.aovs.clear();
  s.aa = false;  // on by default
  EXPECT_EQ(built_after(s), 4u);
  // A mesh draws with the mesh program of the same variant.
  geom::Scene both = sphere;
  both.meshes.push_back(geom::tessellate_sphere({0, 0, 0}, 0.5, 8, 16));
  const auto built_for = [&](const geom::Scene& scene) {
    (void)gl.render(scene, s);
    return gl.programs_built() - 1;
  };
  EXPECT_EQ(built_for(both), 5u);
  // The projection and the patterns' lock are the frame's structure: the surface's and the
  // mesh's programs again, for each (a test of a uniform runs both sides on llvmpipe).
  s.camera.projection = geom::Projection::Orthographic;
  EXPECT_EQ(built_for(both), 7u);
  s.pattern_camera = s.camera;
  EXPECT_EQ(built_for(both), 9u);
  s.pattern_camera->projection = geom::Projection::Perspective;
  EXPECT_EQ(built_for(both), 11u);
  EXPECT_EQ(built_for(both), 11u);
  // A mesh without normals of its own draws with the flat-normal program; one with them
  // keeps its own beside it.
  geom::Scene unnormalled = both;
  unnormalled.meshes.push_back(unnormalled.meshes.front());
  unnormalled.meshes.back().normals.clear();
  EXPECT_EQ(built_for(unnormalled), 12u);
  s.flat_normals = true;  // asked for: every mesh's
  EXPECT_EQ(built_for(both), 12u);
}

}  // namespace
}  // namespace cs::render::gl
