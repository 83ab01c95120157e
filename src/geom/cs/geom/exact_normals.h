#pragma once
// Exact surface normals for meshes that tessellate parametric surfaces (CAD faces). A
// renderer asks this interface instead of interpolating vertex normals, so that what it
// shows no longer depends on the tessellation. The CAD module implements it; geom and the
// renderers never see the CAD kernel.
#include <optional>

#include <cs/core/curvature.h>

#include "cs/geom/ray.h"

namespace cs::geom {

class ExactNormals {
 public:
  virtual ~ExactNormals() = default;
  // The unit normal of the surface that triangle `triangle` of mesh `mesh` tessellates, at
  // the point whose barycentric weights on the triangle are (1 - u - v, u, v) (any sign:
  // points just outside the triangle are asked for by anti-aliasing). With `ray`, the
  // normal where that ray meets the surface itself, found from there (the triangle may lie
  // a deflection away from the surface). Oriented like the triangle's winding. nullopt
  // where the surface has no normal (a pole, a cone's apex) or where the mesh or triangle
  // has no surface behind it.
  [[nodiscard]] virtual std::optional<Vec3> normal(unsigned mesh, unsigned triangle, double u, double v,
                                                   const Ray* ray) const = 0;
  // The principal curvatures and directions of that surface at the same point (with `ray`:
  // where the ray meets it), from its first and second fundamental forms, signed against
  // the normal that normal() returns; nullopt where normal() has none or the surface has
  // no second derivatives there.
  [[nodiscard]] virtual std::optional<core::Curvature> curvature(unsigned mesh, unsigned triangle, double u, double v,
                                                                 const Ray* ray) const {
    (void)mesh, (void)triangle, (void)u, (void)v, (void)ray;
    return std::nullopt;
  }
};

}  // namespace cs::geom
