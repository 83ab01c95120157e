#include "cs/render/aov.h"

#include <array>
#include <utility>

namespace cs::render {
namespace {
constexpr std::array<std::pair<Aov, const char*>, 21> kNames{{{Aov::SC, "s_c"},
                                                              {Aov::SH, "s_h"},
                                                              {Aov::Fade, "fade"},
                                                              {Aov::Alpha, "alpha"},
                                                              {Aov::NdotL, "ndotl"},
                                                              {Aov::NX, "nx"},
                                                              {Aov::NY, "ny"},
                                                              {Aov::NZ, "nz"},
                                                              {Aov::Depth, "depth"},
                                                              {Aov::Mask, "mask"},
                                                              {Aov::K1, "k1"},
                                                              {Aov::K2, "k2"},
                                                              {Aov::Mean, "mean"},
                                                              {Aov::Gauss, "gauss"},
                                                              {Aov::Radius, "radius"},
                                                              {Aov::ShapeIndex, "shape_index"},
                                                              {Aov::Curvedness, "curvedness"},
                                                              {Aov::Draft, "draft"},
                                                              {Aov::Dir1X, "dir1_x"},
                                                              {Aov::Dir1Y, "dir1_y"},
                                                              {Aov::Dir1Z, "dir1_z"}}};
}  // namespace

bool is_analysis(Aov a) { return static_cast<int>(a) >= static_cast<int>(Aov::K1); }

std::string to_string(Aov a) {
  for (const auto& [aov, name] : kNames)
    if (aov == a) return name;
  return "?";
}

std::optional<Aov> aov_from_string(const std::string& name) {
  for (const auto& [aov, n] : kNames)
    if (name == n) return aov;
  return std::nullopt;
}

std::vector<std::string> aov_names() {
  std::vector<std::string> names;
  for (const auto& [aov, n] : kNames) names.emplace_back(n);
  return names;
}

}  // namespace cs::render
