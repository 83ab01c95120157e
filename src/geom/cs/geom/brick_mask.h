#pragma once
// Empty-space skipping for rays through a scalar volume: the grid cut into bricks of
// kBrick^3 cells, each marked by whether its samples' value range [lo, hi] (corners
// included, so every trilinear value inside lies within it) may matter to the ray: for an
// isosurface, whether it straddles the iso value; for DVR, whether the transfer function is
// anywhere opaque over it. Rays jump across unmarked bricks.
#include <functional>
#include <vector>

#include "cs/geom/scalar_volume.h"
#include "cs/geom/transfer_function.h"

namespace cs::geom {

class BrickMask {
 public:
  static constexpr int kBrick = 8;
  // Marks each brick where `matters(lo, hi)` holds for its samples' range.
  BrickMask(const ScalarVolume& volume, const std::function<bool(float lo, float hi)>& matters);

  // Whether the brick holding index point g is marked (points outside clamp to the border).
  [[nodiscard]] bool matters(const Vec3& g) const;
  // The ray parameter where the ray o + t d (index space) leaves the brick holding o + t d.
  [[nodiscard]] double exit(const Vec3& o, const Vec3& d, double t) const;
  [[nodiscard]] std::size_t marked() const;
  [[nodiscard]] std::size_t bricks() const { return mask_.size(); }
  // Bricks an axis and the marks (x fastest, 1: matters), for the GPU's copy.
  [[nodiscard]] const glm::ivec3& dims() const { return bricks_; }
  [[nodiscard]] const std::vector<unsigned char>& marks() const { return mask_; }

 private:
  [[nodiscard]] glm::ivec3 brick_of(const Vec3& g) const;
  glm::ivec3 bricks_{0};
  std::vector<unsigned char> mask_;
};

// DVR's bricks: those where `tf` is anywhere opaque over the samples' range.
[[nodiscard]] BrickMask opaque_bricks(const ScalarVolume& volume, const TransferFunction& tf);

}  // namespace cs::geom
