#include "surface_normals.h"

#include <cmath>

#include <BRep_Tool.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

namespace cs::cad {

std::optional<geom::Vec3> FaceSurface::normal(double u, double v) const {
  gp_Pnt p;
  gp_Vec du, dv;
  try {
    // Geom_Surface evaluation keeps no cache (Open CASCADE 7), so threads may share it.
    surface->D1(u, v, p, du, dv);
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
  const gp_Vec n = du.Crossed(dv);
  const double len = n.Magnitude();
  // Relative to the tangents: a pole has a (near) zero cross product of non-zero tangents.
  if (!(len > 1e-12 * du.Magnitude() * dv.Magnitude()) || !std::isfinite(len)) return std::nullopt;
  const double s = (reversed ? -1.0 : 1.0) / len;
  return geom::Vec3{n.X() * s, n.Y() * s, n.Z() * s};
}

std::optional<FaceSurface> face_surface(const TopoDS_Face& face) {
  // The one-argument form returns the surface with the face's location applied.
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (s.IsNull()) return std::nullopt;
  return FaceSurface{s, face.Orientation() == TopAbs_REVERSED};
}

}  // namespace cs::cad
