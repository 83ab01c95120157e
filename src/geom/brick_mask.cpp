#include "cs/geom/brick_mask.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace cs::geom {

BrickMask::BrickMask(const ScalarVolume& volume, const std::function<bool(float, float)>& matters) {
  const glm::ivec3 n = volume.dims();
  bricks_ = (n - 2) / kBrick + 1;
  mask_.assign(static_cast<std::size_t>(bricks_.x) * bricks_.y * bricks_.z, 0);
  const auto& v = volume.values();
  for (int bz = 0; bz < bricks_.z; ++bz)
    for (int by = 0; by < bricks_.y; ++by)
      for (int bx = 0; bx < bricks_.x; ++bx) {
        float lo = INFINITY, hi = -INFINITY;
        for (int k = bz * kBrick; k <= std::min(n.z - 1, (bz + 1) * kBrick); ++k)
          for (int j = by * kBrick; j <= std::min(n.y - 1, (by + 1) * kBrick); ++j)
            for (int i = bx * kBrick; i <= std::min(n.x - 1, (bx + 1) * kBrick); ++i) {
              const float s = v[(static_cast<std::size_t>(k) * n.y + j) * n.x + i];
              lo = std::min(lo, s);
              hi = std::max(hi, s);
            }
        mask_[(static_cast<std::size_t>(bz) * bricks_.y + by) * bricks_.x + bx] = matters(lo, hi) ? 1 : 0;
      }
}

glm::ivec3 BrickMask::brick_of(const Vec3& g) const {
  return glm::clamp(glm::ivec3(glm::floor(g / double(kBrick))), glm::ivec3(0), bricks_ - 1);
}

bool BrickMask::matters(const Vec3& g) const {
  const glm::ivec3 b = brick_of(g);
  return mask_[(static_cast<std::size_t>(b.z) * bricks_.y + b.y) * bricks_.x + b.x] != 0;
}

double BrickMask::exit(const Vec3& o, const Vec3& d, double t) const {
  const glm::ivec3 b = brick_of(o + t * d);
  double out = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-300) continue;
    const double face = (d[a] > 0 ? b[a] + 1 : b[a]) * double(kBrick);
    out = std::min(out, (face - o[a]) / d[a]);
  }
  return out;
}

std::size_t BrickMask::marked() const { return static_cast<std::size_t>(std::count(mask_.begin(), mask_.end(), 1)); }

BrickMask opaque_bricks(const ScalarVolume& volume, const TransferFunction& tf) {
  return BrickMask(volume, [&tf](float lo, float hi) { return tf.max_opacity(lo, hi) > 0; });
}

}  // namespace cs::geom
