#pragma once
// Exact surfaces behind a torus mesh (geom::tessellate_torus(1, 0.4, ...)): the analytic
// torus at the mesh point asked for, a stand-in for a CAD part's B-rep in tests that must
// not need Open CASCADE. Triangle 0 has no surface behind it.
#include <cs/geom/exact_normals.h>
#include <cs/geom/torus.h>
#include <cs/geom/triangle_mesh.h>

namespace cs::test {

class TorusBehindTheMesh final : public geom::ExactNormals {
 public:
  explicit TorusBehindTheMesh(const geom::TriangleMesh& m) : mesh_(m) {}
  std::optional<geom::Vec3> normal(unsigned mesh, unsigned triangle, double u, double v,
                                   const geom::Ray*) const override {
    if (mesh != 0 || triangle == 0) return std::nullopt;
    return torus_.normal(point(triangle, u, v));
  }
  std::optional<core::Curvature> curvature(unsigned mesh, unsigned triangle, double u, double v,
                                           const geom::Ray*) const override {
    if (mesh != 0 || triangle == 0) return std::nullopt;
    return torus_.curvature(point(triangle, u, v));
  }

 private:
  [[nodiscard]] geom::Vec3 point(unsigned triangle, double u, double v) const {
    const std::uint32_t* t = &mesh_.indices[3 * std::size_t{triangle}];
    return (1 - u - v) * geom::Vec3(mesh_.positions[t[0]]) + u * geom::Vec3(mesh_.positions[t[1]]) +
           v * geom::Vec3(mesh_.positions[t[2]]);
  }
  const geom::TriangleMesh& mesh_;
  geom::Torus torus_{1.0, 0.4};
};

}  // namespace cs::test
