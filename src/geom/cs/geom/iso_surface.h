#pragma once
// The isosurface f = iso of a scalar volume as a surface the renderers intersect (the
// volumes issue's "iso" mode): rays are marched through the grid in index space in steps of
// `step` voxels, and the first crossing is refined by bisection; the normal is the
// gradient's direction. Its shader form (iso_volume.glsl) marches the same way on the
// samples the gl backend uploads as a 3D texture.
#include <memory>
#include <vector>

#include "cs/geom/analytic_surface.h"
#include "cs/geom/brick_mask.h"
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
  // The bricks that may hold the surface (gl skips the others as the cpu does).
  [[nodiscard]] const BrickMask& crossing_bricks() const { return crossing_; }
  // params[0..2]: the rows of world_to_index (affine); [3]: dims, iso; [4].x: the step.
  [[nodiscard]] std::optional<ShaderForm> shader_form() const override;

 private:
  std::shared_ptr<const ScalarVolume> volume_;
  double iso_, step_;
  // Empty-space skipping: bricks whose samples all lie on one side of the iso value cannot
  // hold the surface, so rays jump across them.
  BrickMask crossing_;
};

}  // namespace cs::geom
