#include "cs/geom/iso_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace cs::geom {

namespace {
const ScalarVolume& checked(const std::shared_ptr<const ScalarVolume>& v) {
  if (!v) throw std::invalid_argument("an isosurface needs a volume");
  return *v;
}
}  // namespace

IsoSurface::IsoSurface(std::shared_ptr<const ScalarVolume> volume, double iso, double step)
    : volume_(std::move(volume)),
      iso_(iso),
      step_(step),
      crossing_(checked(volume_), [iso](float lo, float hi) { return lo <= iso && hi >= iso; }) {
  if (!std::isfinite(iso)) throw std::invalid_argument("the iso value must be finite");
  if (!(step > 0 && step <= 1)) throw std::invalid_argument("the isosurface step must be in (0, 1] voxels");
}

std::optional<ShaderForm> IsoSurface::shader_form() const {
  ShaderForm f;
  f.kind = ShaderForm::Kind::IsoVolume;
  const glm::dmat4& m = volume_->world_to_index();
  for (int r = 0; r < 3; ++r) f.params[static_cast<std::size_t>(r)] = glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]);
  f.params[3] = glm::dvec4(glm::dvec3(volume_->dims()), iso_);
  f.params[4] = glm::dvec4(step_, 0, 0, 0);
  return f;
}

std::optional<SurfaceHit> IsoSurface::intersect(const Ray& ray, double t_min, double t_max) const {
  // The ray in index space (t stays the world ray's parameter: the map is affine).
  const glm::dmat4& m = volume_->world_to_index();
  const Vec3 o(m * glm::dvec4(ray.origin, 1)), d(m * glm::dvec4(ray.direction, 0));
  const glm::ivec3 n = volume_->dims();
  // Clip to the grid's box [0, n - 1].
  double lo = t_min, hi = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-300) {
      if (o[a] < 0 || o[a] > n[a] - 1) return std::nullopt;
      continue;
    }
    double t0 = (0 - o[a]) / d[a], t1 = (n[a] - 1 - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (!(lo < hi)) return std::nullopt;
  const double dt = step_ / glm::length(d);  // `step_` voxels a step
  const auto f = [&](double t) -> std::optional<double> {
    const auto v = volume_->at_index(o + t * d);
    if (!v) return std::nullopt;
    return *v - iso_;
  };
  // Nudged inside so the clipped ends sample the grid.
  lo += 1e-9 * (hi - lo);
  hi -= 1e-9 * (hi - lo);
  auto prev = f(lo);
  double t_prev = lo;
  for (double t = lo + dt; t_prev < hi; t += dt) {
    // A brick without the surface: jump to the last sample inside it. The samples stay on
    // the same lattice lo + k dt as without skipping (all those skipped lie on one side of
    // iso), so the first crossing found is the same, and so is gl's (iso_volume.glsl).
    if (!crossing_.matters(o + t_prev * d)) {
      const double exit = crossing_.exit(o, d, t_prev);
      if (exit >= hi) return std::nullopt;
      // (Rounded down a little, so gl's float finds the same sample or one before it.)
      const double last = lo + std::floor((exit - lo) / dt - 1e-3) * dt;
      if (last > t_prev + 0.5 * dt) {
        t_prev = last;
        prev = f(t_prev);
        t = t_prev;
        continue;
      }
    }
    const double tc = std::min(t, hi);
    const auto cur = f(tc);
    if (prev && cur && ((*prev <= 0) != (*cur <= 0))) {
      // Bisection on [t_prev, tc] to a thousandth of a voxel.
      double a = t_prev, b = tc, fa = *prev;
      for (int i = 0; i < 40 && (b - a) * glm::length(d) > 1e-4; ++i) {
        const double mid = 0.5 * (a + b);
        const auto fm = f(mid);
        if (!fm) break;
        if ((fa <= 0) == (*fm <= 0)) a = mid, fa = *fm;
        else b = mid;
      }
      const double t_hit = 0.5 * (a + b);
      const Vec3 g = volume_->gradient_at_index(o + t_hit * d);
      SurfaceHit hit;
      hit.t = t_hit;
      const double len = glm::length(g);
      hit.normal = len > 0 ? g / len : -ray.direction;  // flat gradient: face the viewer
      return hit;
    }
    prev = cur;
    t_prev = tc;
  }
  return std::nullopt;
}

}  // namespace cs::geom
