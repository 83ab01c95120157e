#pragma once
// The isosurface f = iso of a scalar volume as a surface the renderers intersect (the
// volumes issue's "iso" mode): rays are marched through the grid in index space in steps of
// `step` voxels, and the first crossing is refined by bisection; the normal is the
// gradient's direction. No shader form: the cpu renderer draws it.
#include <memory>

#include "cs/geom/analytic_surface.h"
#include "cs/geom/scalar_volume.h"

namespace cs::geom {

class IsoSurface final : public AnalyticSurface {
 public:
  IsoSurface(std::shared_ptr<const ScalarVolume> volume, double iso, double step = 0.5);
  [[nodiscard]] std::optional<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const override;
  [[nodiscard]] Bounds bounds() const override { return volume_->bounds(); }
  [[nodiscard]] double iso() const { return iso_; }

 private:
  std::shared_ptr<const ScalarVolume> volume_;
  double iso_, step_;
};

}  // namespace cs::geom
