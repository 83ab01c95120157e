#pragma once
// Exact normals of Open CASCADE faces at parameter points. Private to src/cad.
#include <optional>
#include <utility>

#include <Geom_Surface.hxx>
#include <TopoDS_Face.hxx>

#include <cs/core/curvature.h>
#include <cs/geom/ray.h>

namespace cs::cad {

// One face's surface, in world space, with the face's orientation.
struct FaceSurface {
  Handle(Geom_Surface) surface;
  bool reversed = false;

  // The unit normal at (u, v), pointing out of the face's material side; nullopt where the
  // surface has none (a pole, an apex) or its evaluation fails.
  [[nodiscard]] std::optional<geom::Vec3> normal(double u, double v) const;
  // Where `ray` meets the surface, by Newton's method from (u, v); nullopt if it does not
  // converge near there.
  [[nodiscard]] std::optional<std::pair<double, double>> locate(const geom::Ray& ray, double u, double v) const;
  // The principal curvatures at (u, v) from the surface's first and second derivatives (its
  // fundamental forms, core/curvature.h), signed against normal(u, v); nullopt where that
  // has no normal (a pole, an apex) or the surface has no second derivatives there.
  [[nodiscard]] std::optional<core::Curvature> curvature(double u, double v) const;
};

// nullopt if the face has no surface.
[[nodiscard]] std::optional<FaceSurface> face_surface(const TopoDS_Face& face);

}  // namespace cs::cad
