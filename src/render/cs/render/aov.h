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
};

[[nodiscard]] std::string to_string(Aov a);  // "s_c", "s_h", "fade", "alpha", "ndotl", ...
[[nodiscard]] std::optional<Aov> aov_from_string(const std::string& name);
[[nodiscard]] std::vector<std::string> aov_names();

}  // namespace cs::render
