#pragma once
// What a renderer draws: analytic surfaces and triangle meshes, plus the view that shows
// them well. Scenes own their geometry; renderers only read it.
#include <memory>
#include <string>
#include <vector>

#include "cs/geom/analytic_surface.h"
#include "cs/geom/camera.h"
#include "cs/geom/triangle_mesh.h"

namespace cs::geom {

struct Scene {
  std::string name;
  std::vector<std::shared_ptr<const AnalyticSurface>> surfaces;
  std::vector<TriangleMesh> meshes;
  Camera camera;  // a view that frames the scene

  [[nodiscard]] Bounds bounds() const;
};

// A camera looking at `bounds` from direction `from` (world), framing it with a margin.
[[nodiscard]] Camera framing_camera(const Bounds& bounds, const Vec3& from, double fov_y);

}  // namespace cs::geom
