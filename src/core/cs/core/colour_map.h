#pragma once
// Colour maps for colouring by a scalar (curves by speed or time): piecewise linear in RGB
// between published control points.
#include <optional>
#include <string>
#include <vector>

#include "cs/core/math.h"

namespace cs::core {

class ColourMap {
 public:
  // viridis (matplotlib's, perceptually uniform; the default), cool-warm (Moreland's
  // diverging map, ParaView's default), grey (black to white). nullopt for another name.
  static std::optional<ColourMap> named(const std::string& name);
  static std::vector<std::string> names();

  // The colour at t in [0, 1] (clamped; NaN gives the lowest colour).
  [[nodiscard]] Rgb at(double t) const;

 private:
  explicit ColourMap(std::vector<Rgb> stops) : stops_(std::move(stops)) {}
  std::vector<Rgb> stops_;  // evenly spaced over [0, 1]
};

}  // namespace cs::core
