#include "cs/core/colour_map.h"

#include <algorithm>
#include <cmath>

namespace cs::core {

std::optional<ColourMap> ColourMap::named(const std::string& name) {
  if (name == "viridis")  // matplotlib's _viridis_data at 0, 1/8, ..., 1
    return ColourMap({{0.267004, 0.004874, 0.329415}, {0.282327, 0.140926, 0.457517}, {0.253935, 0.265254, 0.529983},
                      {0.206756, 0.371758, 0.553117}, {0.163625, 0.471133, 0.558148}, {0.127568, 0.566949, 0.550556},
                      {0.134692, 0.658636, 0.517649}, {0.266941, 0.748751, 0.440573}, {0.477504, 0.821444, 0.318195},
                      {0.741388, 0.873449, 0.149561}, {0.993248, 0.906157, 0.143936}});
  if (name == "cool-warm")  // Moreland 2009: his table at twelfths (ends and middle exact, to 3 digits)
    return ColourMap({{0.230, 0.299, 0.754}, {0.335, 0.444, 0.887}, {0.455, 0.578, 0.970}, {0.580, 0.690, 0.996},
                      {0.699, 0.774, 0.960}, {0.806, 0.817, 0.871}, {0.865, 0.865, 0.865}, {0.931, 0.785, 0.702},
                      {0.957, 0.690, 0.567}, {0.945, 0.575, 0.443}, {0.898, 0.447, 0.334}, {0.818, 0.313, 0.240},
                      {0.706, 0.016, 0.150}});
  if (name == "grey") return ColourMap({{0, 0, 0}, {1, 1, 1}});
  return std::nullopt;
}

std::vector<std::string> ColourMap::names() { return {"viridis", "cool-warm", "grey"}; }

Rgb ColourMap::at(double t) const {
  if (!(t > 0)) return stops_.front();
  if (t >= 1) return stops_.back();
  const double x = t * static_cast<double>(stops_.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const double f = x - static_cast<double>(i);
  return (1 - f) * stops_[i] + f * stops_[i + 1];
}

}  // namespace cs::core
