#include "surface_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include <cs/geom/mesh_curvature.h>

namespace cs::render {

SurfaceAnalysis::SurfaceAnalysis(const geom::Scene& scene, const RenderSettings& s)
    : scene_(scene), params_(s.analysis), exact_(scene.exact_normals.get()) {
  const auto wants = [&](std::initializer_list<Aov> channels) {
    return std::any_of(s.aovs.begin(), s.aovs.end(),
                       [&](Aov a) { return std::find(channels.begin(), channels.end(), a) != channels.end(); });
  };
  using A = Aov;
  needs_curvature_ = s.analysis.kind == core::AnalysisKind::Curvature ||
                     wants({A::K1, A::K2, A::Mean, A::Gauss, A::Radius, A::ShapeIndex, A::Curvedness, A::Dir1X,
                            A::Dir1Y, A::Dir1Z});
  needs_draft_ = s.analysis.kind == core::AnalysisKind::Draft || wants({A::Draft});
  pull_ = glm::normalize(s.analysis.pull ? *s.analysis.pull : s.camera.up);
  if (!needs_curvature_ || exact_) return;
  estimated_.resize(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    if (scene.meshes[m].curvature.size() != scene.meshes[m].positions.size())
      // No fraction of the render is done yet, but a cancelled render (a progress callback
      // that throws) stops the estimate too: it takes seconds on big meshes.
      estimated_[m] = geom::estimate_vertex_curvature(scene.meshes[m], [&](double) {
        if (s.progress) s.progress(0.0);
      });
}

std::optional<core::Curvature> SurfaceAnalysis::curvature(const Hit& hit, const geom::Ray& ray) const {
  if (hit.surface) return hit.surface->curvature(ray.at(hit.t));
  if (hit.mesh < 0) return std::nullopt;
  const auto m = static_cast<std::size_t>(hit.mesh);
  if (exact_) return exact_->curvature(static_cast<unsigned>(hit.mesh), hit.triangle, hit.u, hit.v, &ray);
  const std::vector<core::CurvatureTensor>& tensors =
      estimated_[m].empty() ? scene_.meshes[m].curvature : estimated_[m];
  const std::uint32_t* corner = &scene_.meshes[m].indices[3 * std::size_t{hit.triangle}];
  const core::CurvatureTensor t = core::blend(tensors[corner[0]], tensors[corner[1]], tensors[corner[2]],
                                              1 - hit.u - hit.v, hit.u, hit.v);
  return core::curvature_from_tensor(t, hit.normal);
}

geom::Vec3 SurfaceAnalysis::outward_normal(const Hit& hit, const geom::Ray& ray) const {
  if (exact_ && hit.mesh >= 0)
    if (auto n = exact_->normal(static_cast<unsigned>(hit.mesh), hit.triangle, hit.u, hit.v, &ray)) return *n;
  return hit.normal;
}

double SurfaceAnalysis::map_value(const std::optional<core::Curvature>& c, const geom::Vec3& outward) const {
  if (params_.kind == core::AnalysisKind::Draft) return draft(outward);
  return c ? core::value(*c, params_.quantity) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace cs::render
