#include "cpu_renderer.h"

#include <atomic>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "embree_meshes.h"

namespace cs::render {

std::pair<double, double> sample_offset(int s) {
  if (s == 0) return {0.5, 0.5};
  // R2 sequence (Roberts 2018): fractional parts of s / g and s / g^2, g the plastic number.
  constexpr double g = 1.32471795724474602596;
  const double x = 0.5 + s / g, y = 0.5 + s / (g * g);
  return {x - std::floor(x), y - std::floor(y)};
}

namespace {

struct Hit {
  double t = INFINITY;
  geom::Vec3 normal{0};
};

Hit nearest_hit(const geom::Scene& scene, const EmbreeMeshes& meshes, const geom::Ray& ray) {
  Hit best;
  for (const auto& s : scene.surfaces)
    if (auto h = s->intersect(ray, 0.0, best.t)) best = {h->t, h->normal};
  if (auto h = meshes.intersect(ray, 0.0, best.t)) best = {h->t, h->normal};
  return best;
}

void write_aovs(Frame& f, std::size_t pixel, const core::ShadingTerms& t, const geom::Vec3& n,
                double depth) {
  if (f.aovs.empty()) return;
  float* out = f.aov_data.data() + pixel * f.aovs.size();
  for (std::size_t c = 0; c < f.aovs.size(); ++c) {
    double v = 0;
    switch (f.aovs[c]) {
      case Aov::SC: v = t.s_c; break;
      case Aov::SH: v = t.s_h; break;
      case Aov::Fade: v = t.fade; break;
      case Aov::Alpha: v = t.alpha; break;
      case Aov::NdotL: v = t.n_dot_l; break;
      case Aov::NX: v = n.x; break;
      case Aov::NY: v = n.y; break;
      case Aov::NZ: v = n.z; break;
      case Aov::Depth: v = depth; break;
      case Aov::Mask: v = 1; break;
    }
    out[c] = static_cast<float>(v);
  }
}

}  // namespace

Frame CpuRenderer::render(const geom::Scene& scene, const RenderSettings& s) {
  if (auto e = validate(s); !e.empty()) throw std::runtime_error(e);
  Frame frame(s.width, s.height, s.aovs);
  const geom::CameraFrame cf = camera_frame(s.camera);
  const core::Vec3 light = world_light(s.light, cf);
  const core::ShadingModel model(s.shading, s.eval);
  const EmbreeMeshes meshes(scene.meshes, s.flat_normals);
  std::atomic<int> rows_done{0};

  tbb::parallel_for(tbb::blocked_range<int>(0, s.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < s.width; ++x) {
        const std::size_t pixel = frame.pixel(x, y);
        core::Rgb sum{0};
        for (int k = 0; k < s.spp; ++k) {
          const auto [ox, oy] = sample_offset(k);
          const geom::Ray ray = primary_ray(s.camera, cf, s.width, s.height, x + ox, y + oy);
          const Hit hit = nearest_hit(scene, meshes, ray);
          if (!std::isfinite(hit.t)) {
            sum += s.background;
            continue;
          }
          const core::Vec3 to_viewer = -ray.direction;
          // Shade the side that faces the viewer.
          const core::Vec3 n = glm::dot(hit.normal, to_viewer) < 0 ? -hit.normal : hit.normal;
          const core::ShadingTerms t = model.shade({n, light, to_viewer, cf.up});
          sum += t.colour;
          if (k == 0) write_aovs(frame, pixel, t, n, hit.t * glm::dot(ray.direction, -cf.back));
        }
        const core::Rgb c = sum / static_cast<double>(s.spp);
        for (int ch = 0; ch < 3; ++ch) frame.rgb[3 * pixel + ch] = static_cast<float>(c[ch]);
      }
    const int done = rows_done += static_cast<int>(rows.size());
    if (s.progress) s.progress(static_cast<double>(done) / s.height);
  });
  return frame;
}

}  // namespace cs::render
