#include "volume_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

namespace cs::render {
namespace {

// The ray's parameter range inside the volume's index box, or false.
bool clip(const geom::ScalarVolume& v, const core::Vec3& o, const core::Vec3& d, double& lo, double& hi) {
  const glm::ivec3 n = v.dims();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-300) {
      if (o[a] < 0 || o[a] > n[a] - 1) return false;
      continue;
    }
    double t0 = -o[a] / d[a], t1 = (n[a] - 1 - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return lo < hi;
}

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

VolumePass::VolumePass(const geom::Scene& scene, const core::ShadingModel& model, const PatternFrame& pattern)
    : scene_(scene), model_(model), pattern_(pattern) {
  for (const geom::VolumeObject& vo : scene.volumes) {
    if (vo.mode != geom::VolumeMode::Dvr) {
      opaque_.emplace_back();
      continue;
    }
    opaque_.emplace_back(geom::opaque_bricks(*vo.volume, *vo.transfer));
  }
}

core::Rgb VolumePass::composite(const geom::Ray& ray, double t_limit, const core::Rgb& behind, double jitter) const {
  core::Rgb out = behind;
  // Front to back over the volumes in order (each composited over what lies behind it).
  for (std::size_t vi = scene_.volumes.size(); vi-- > 0;) {
    const geom::VolumeObject& vo = scene_.volumes[vi];
    const geom::ScalarVolume& v = *vo.volume;
    const glm::dmat4& m = v.world_to_index();
    const core::Vec3 o(m * glm::dvec4(ray.origin, 1)), d(m * glm::dvec4(ray.direction, 0));
    double lo = 0, hi = t_limit;
    if (!clip(v, o, d, lo, hi)) continue;
    const double dt = vo.step / glm::length(d);
    const geom::TransferFunction& tf = *vo.transfer;
    const double window = tf.hi() - tf.lo();
    if (vo.mode == geom::VolumeMode::Mip) {
      double best = -INFINITY;
      for (double t = lo; t <= hi; t += dt)
        if (const auto s = v.at_index(o + t * d)) best = std::max(best, *s);
      if (const auto s = v.at_index(o + hi * d)) best = std::max(best, *s);
      if (!std::isfinite(best)) continue;
      out = glm::max(out, tf.at(best).rgb);
      continue;
    }
    const geom::BrickMask& opaque = *opaque_[vi];
    core::Rgb colour{0};
    double alpha = 0;
    // A start jittered within the first step: neighbouring rays sample at other depths, so
    // no wood-grain rings of equal sampling show.
    const double start = lo + jitter * dt;
    for (double k = 0, t = start; t <= hi && alpha < 0.995; t = start + ++k * dt) {
      const core::Vec3 g = o + t * d;
      if (!opaque.matters(g)) {  // on to the first sample of the lattice past the brick
        // (Rounded down a little, as volume.frag's float does, never past a sample that counts.)
        k = std::max(k, std::ceil((opaque.exit(o, d, t) - start) / dt - 1e-3) - 1);
        continue;
      }
      const auto s = v.at_index(g);
      if (!s) continue;
      const geom::TransferFunction::Sample c = tf.at(*s);
      if (c.opacity <= 0) continue;
      const double a = 1 - std::pow(1 - c.opacity, vo.step);  // opacity is per voxel of path
      core::Rgb shaded = c.rgb;
      const double w = smoothstep(vo.gradient_lo, vo.gradient_hi, glm::length(v.index_gradient(g)) / window);
      if (w > 0) {
        const core::Vec3 grad = v.gradient_at_index(g);
        core::Vec3 n = glm::normalize(grad);
        if (glm::dot(n, ray.direction) > 0) n = -n;  // towards the viewer
        const core::Vec3 view = pattern_.view(ray.origin + t * ray.direction, ray.direction);
        shaded = (1 - w) * c.rgb + w * model_.shade({n, pattern_.light, view, pattern_.up}, {}, false, c.rgb).colour;
      }
      colour += (1 - alpha) * a * shaded;
      alpha += (1 - alpha) * a;
    }
    out = colour + (1 - alpha) * out;
  }
  return out;
}

double volume_jitter(int x, int y, int k) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 1973u + static_cast<std::uint32_t>(y) * 9277u +
                    static_cast<std::uint32_t>(k) * 26699u;
  h = h * 747796405u + 2891336453u;  // PCG (Jarzynski and Olano 2020)
  h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
  h = (h >> 22u) ^ h;
  return static_cast<double>(h >> 8) / 16777216.0;
}

}  // namespace cs::render
