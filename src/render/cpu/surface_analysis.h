#pragma once
// Curvature and draft at the cpu backend's hits: where each comes from (an analytic
// surface's closed form, a CAD face's B-rep, a mesh's interpolated vertex tensors) and the
// value a curvature or draft map shows.
#include <optional>
#include <vector>

#include <cs/core/curvature.h>
#include <cs/geom/scene.h>

#include "cs/render/render_settings.h"

namespace cs::render {

// What the renderer knows about a hit.
struct Hit {
  double t = INFINITY;
  geom::Vec3 normal{0};  // the shading normal, outward (not yet turned to the viewer)
  int mesh = -1;         // which mesh, if a mesh was hit
  unsigned triangle = 0;
  double u = 0, v = 0;  // barycentric weights of the triangle's second and third vertex
  const geom::AnalyticSurface* surface = nullptr;  // which surface, if an analytic one was hit
};

class SurfaceAnalysis {
 public:
  // Estimates the vertex tensors of meshes that have none when curvature is needed (a
  // curvature map or channel) and the scene has no exact surfaces behind its meshes.
  SurfaceAnalysis(const geom::Scene& scene, const RenderSettings& s);

  [[nodiscard]] bool needs_curvature() const { return needs_curvature_; }
  [[nodiscard]] bool active() const { return needs_curvature_ || needs_draft_; }
  // nullopt where the surface has no curvature there.
  [[nodiscard]] std::optional<core::Curvature> curvature(const Hit& hit, const geom::Ray& ray) const;
  // The normal the analyses take: the exact surface's where the scene has one (whether or
  // not the shading takes it), else the hit's.
  [[nodiscard]] geom::Vec3 outward_normal(const Hit& hit, const geom::Ray& ray) const;
  // The draft angle of an outward normal, radians.
  [[nodiscard]] double draft(const geom::Vec3& outward) const { return core::draft_angle(outward, pull_); }
  // The map's value: the curvature quantity, or the draft angle; NaN where there is none.
  [[nodiscard]] double map_value(const std::optional<core::Curvature>& c, const geom::Vec3& outward) const;

 private:
  const geom::Scene& scene_;
  const core::AnalysisParams& params_;
  const geom::ExactNormals* exact_;
  bool needs_curvature_ = false, needs_draft_ = false;
  geom::Vec3 pull_{0, 0, 1};
  std::vector<std::vector<core::CurvatureTensor>> estimated_;  // per mesh, where it had none
};

}  // namespace cs::render
