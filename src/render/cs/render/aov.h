#pragma once
// Arbitrary output variables: float channels a renderer writes beside the colour.
#include <optional>
#include <string>
#include <vector>

namespace cs::render {

enum class Aov {
  SC,     // s_c: g_c(alpha), raw sum, no clamp, no Lambert modulation (filtered with AA)
  SH,     // s_h: g_h of Eq. 5's angle, before fading
  Fade,   // the hatching fade weight
  Alpha,  // arccos(R.V), radians
  NdotL,  // N.L (N facing the viewer)
  NX, NY, NZ,  // the shading normal in world space, facing the viewer
  Depth,  // distance from the eye along the view direction (0 off the object)
  Mask,   // 1 on the object, 0 on the background
  // Surface analysis (core/curvature.h), NaN where the surface has no value there (a curve,
  // a pole, a mesh vertex without a fit): principal curvatures k1 >= k2 and mean, Gaussian,
  // in 1/model units, positive where the surface bends away from its outward normal;
  // radius 1/max(|k1|, |k2|) (inf where flat), shape index, curvedness; the draft angle
  // against the pull direction in degrees; the direction of k1 (world).
  K1, K2, Mean, Gauss, Radius, ShapeIndex, Curvedness, Draft, Dir1X, Dir1Y, Dir1Z,
};

// True for the surface-analysis channels (they need curvature or the pull direction).
[[nodiscard]] bool is_analysis(Aov a);

[[nodiscard]] std::string to_string(Aov a);  // "s_c", "s_h", "fade", "alpha", "ndotl", ...
[[nodiscard]] std::optional<Aov> aov_from_string(const std::string& name);
[[nodiscard]] std::vector<std::string> aov_names();

}  // namespace cs::render
