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

std::optional<geom::Vec3> FaceSurface::normal_along(const geom::Ray& ray, double u, double v) const {
  const gp_Vec d(ray.direction.x, ray.direction.y, ray.direction.z);
  const gp_Pnt o(ray.origin.x, ray.origin.y, ray.origin.z);
  gp_Pnt p;
  gp_Vec du, dv;
  try {
    surface->D1(u, v, p, du, dv);
    double t = gp_Vec(o, p).Dot(d);
    // Solve S(u, v) - (o + t d) = 0 for (u, v, t): J = [Su Sv -d].
    for (int iteration = 0; iteration < 8; ++iteration) {
      const gp_Vec f(o.Translated(t * d), p);  // S - (o + t d)
      const double scale = du.Magnitude() + dv.Magnitude();
      const gp_Vec minus_d = -d;
      const double det = du.Dot(dv.Crossed(minus_d));
      if (!(std::abs(det) > 1e-300)) return std::nullopt;
      // Cramer's rule for J x = -f.
      const gp_Vec r = -f;
      const double step_u = r.Dot(dv.Crossed(minus_d)) / det;
      const double step_v = du.Dot(r.Crossed(minus_d)) / det;
      const double step_t = du.Dot(dv.Crossed(r)) / det;
      u += step_u;
      v += step_v;
      t += step_t;
      surface->D1(u, v, p, du, dv);
      if (std::sqrt(step_u * step_u + step_v * step_v) * scale < 1e-9 * (1.0 + std::abs(t))) break;
      if (iteration == 7) return std::nullopt;
    }
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
  return normal(u, v);
}

std::optional<FaceSurface> face_surface(const TopoDS_Face& face) {
  // The one-argument form returns the surface with the face's location applied.
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (s.IsNull()) return std::nullopt;
  return FaceSurface{s, face.Orientation() == TopAbs_REVERSED};
}

}  // namespace cs::cad
