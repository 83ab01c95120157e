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

std::optional<std::pair<double, double>> FaceSurface::locate(const geom::Ray& ray, double u, double v) const {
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
    // Past the end of a parameter range that is not periodic (beyond a sphere's pole) the
    // same point has the opposite parametric normal: no hit there.
    double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
    surface->Bounds(u0, u1, v0, v1);
    const double slack = 1e-9;
    if (!surface->IsUPeriodic() && (u < u0 - slack * (1 + std::abs(u0)) || u > u1 + slack * (1 + std::abs(u1))))
      return std::nullopt;
    if (!surface->IsVPeriodic() && (v < v0 - slack * (1 + std::abs(v0)) || v > v1 + slack * (1 + std::abs(v1))))
      return std::nullopt;
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
  return std::pair{u, v};
}

std::optional<core::Curvature> FaceSurface::curvature(double u, double v) const {
  const std::optional<geom::Vec3> n = normal(u, v);  // the face's outward normal
  if (!n) return std::nullopt;
  gp_Pnt p;
  gp_Vec du, dv, duu, dvv, duv;
  try {
    surface->D2(u, v, p, du, dv, duu, dvv, duv);
  } catch (const Standard_Failure&) {
    return std::nullopt;  // not C2 there
  }
  const auto vec = [](const gp_Vec& w) { return geom::Vec3{w.X(), w.Y(), w.Z()}; };
  // The fundamental forms against the face's own outward normal, so that the sign follows
  // the face's orientation (Open CASCADE's local properties take D1U x D1V, whichever way
  // the face faces, and flip near poles).
  return core::curvature_from_derivatives(vec(du), vec(dv), vec(duu), vec(duv), vec(dvv), *n);
}

std::optional<FaceSurface> face_surface(const TopoDS_Face& face) {
  // The one-argument form returns the surface with the face's location applied.
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (s.IsNull()) return std::nullopt;
  return FaceSurface{s, face.Orientation() == TopAbs_REVERSED};
}

}  // namespace cs::cad
