#pragma once
// The built-in analytic scenes, evaluated exactly (no tessellation).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cs/geom/scene.h"
#include "cs/geom/height_field.h"
#include "cs/geom/scalar_volume.h"
#include "cs/geom/study_sphere.h"

namespace cs::geom {

struct SceneOptions {
  StudyPatch study;  // for "study"
  // For the analytic volumes (scalar_volume.h: their isosurface is the scene): the iso
  // value (default: default_iso), the samples an axis and how gradients are taken.
  std::optional<double> iso;
  int volume_samples = 64;
  GradientFilter gradient = GradientFilter::Central;
};

// "sphere" (unit sphere at the origin), "torus" (R = 1, r = 0.4, axis z), "heightfield"
// (a sinusoid whose amplitude decays with distance from the centre), "study" (the
// user-study sphere), "blend" (a plane rising to a raised level through a G1 circular
// fillet for y < 0 and a curvature-continuous G2 blend for y > 0), and the isosurfaces of
// the analytic volumes (analytic_volume_names(): cpu backend only). nullopt if unknown.
[[nodiscard]] std::optional<Scene> builtin_scene(const std::string& name,
                                                 const SceneOptions& options = {});
[[nodiscard]] std::vector<std::string> builtin_scene_names();
inline constexpr const char* kDefaultScene = "blend";

// The blend scene's profiles across the step (x in [-0.5, 0.5], rising by 0.5), exposed
// for tests: two tangent circular arcs (G1: curvature jumps at the ends and the middle)
// and the quintic smoothstep (G2: curvature continuous, zero at both ends).
struct Profile1D {
  double z, dz, d2z;
};
[[nodiscard]] Profile1D blend_profile_g1(double x);
[[nodiscard]] Profile1D blend_profile_g2(double x);
// The height of the decaying sinusoid of "heightfield".
[[nodiscard]] HeightSample decaying_sinusoid(double x, double y);

}  // namespace cs::geom
