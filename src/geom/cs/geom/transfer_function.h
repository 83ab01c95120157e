#pragma once
// A 1D transfer function for direct volume rendering: colour and opacity by the sample's
// value, piecewise linear between control points. Positions are in [0, 1] of the window
// [lo, hi] the function is laid over (a volume's range by default). Opacity is per voxel of
// path (renderers correct it for their step).
#include <optional>
#include <string>
#include <vector>

#include <cs/core/math.h>

namespace cs::geom {

struct TransferPoint {
  double at;       // in [0, 1], increasing
  core::Rgb rgb;   // linear RGB
  double opacity;  // in [0, 1], per voxel
};

class TransferFunction {
 public:
  // At least two points, positions increasing from 0 to 1 (std::invalid_argument otherwise).
  TransferFunction(std::vector<TransferPoint> points, double lo, double hi);
  // "grey" (black to white, opacity rising from 0 to 0.3), "bone" (transparent below the
  // window's middle, then ivory and nearly opaque: CT bone), "hot" (black-red-yellow-white,
  // for simulation data). nullopt for another name.
  static std::optional<TransferFunction> preset(const std::string& name, double lo, double hi);
  static std::vector<std::string> preset_names();

  struct Sample {
    core::Rgb rgb;
    double opacity;
  };
  [[nodiscard]] Sample at(double value) const;
  // The largest opacity over the values [lo, hi] (DVR's empty-space skipping).
  [[nodiscard]] double max_opacity(double lo, double hi) const;
  [[nodiscard]] double lo() const { return lo_; }
  [[nodiscard]] double hi() const { return hi_; }
  [[nodiscard]] const std::vector<TransferPoint>& points() const { return points_; }

 private:
  std::vector<TransferPoint> points_;
  double lo_, hi_;
};

}  // namespace cs::geom
