#pragma once
// The isosurface f = iso of a scalar volume as a surface the renderers intersect (the
// volumes issue's "iso" mode): rays are marched through the grid in index space in steps of
// `step` voxels, and the first crossing is refined by bisection; the normal is the
// gradient's direction. Its shader form (iso_volume.glsl) marches the same way on the
// samples the gl backend uploads as a 3D texture.
#include <memory>
#include <vector>

#include "cs/geom/analytic_surface.h"
#include "cs/geom/scalar_volume.h"

namespace cs::geom {

class IsoSurface final : public AnalyticSurface {
 public:
  IsoSurface(std::shared_ptr<const ScalarVolume> volume, double iso, double step = 0.5);
  [[nodiscard]] std::optional<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;
  [[nodiscard]] Bounds bounds() const override { return volume_->bounds(); }
  [[nodiscard]] double iso() const { return iso_; }
  [[nodiscard]] const ScalarVolume& volume() const { return *volume_; }
  [[nodiscard]] std::shared_ptr<const ScalarVolume> shared_volume() const { return volume_; }
  // params[0..2]: the rows of world_to_index (affine); [3]: dims, iso; [4].x: the step.
  [[nodiscard]] std::optional<ShaderForm> shader_form() const override;

 private:
  // Empty-space skipping: bricks of kBrick voxels whose samples all lie on one side of the
  // iso value cannot hold the surface (trilinear values stay within their corners'), so rays
  // jump across them.
  static constexpr int kBrick = 8;
  [[nodiscard]] bool may_cross(const Vec3& g) const;
  [[nodiscard]] double brick_exit(const Vec3& o, const Vec3& d, double t) const;

  std::shared_ptr<const ScalarVolume> volume_;
  double iso_, step_;
  glm::ivec3 bricks_{0};
  std::vector<unsigned char> crossing_;  // per brick: 1 if its samples straddle iso
};

}  // namespace cs::geom
