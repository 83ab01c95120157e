#include "surface_normals.h"

#include <cmath>

#include <BRep_Tool.hxx>
#include <GeomLProp_SLProps.hxx>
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
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
  return std::pair{u, v};
}

std::optional<core::Curvature> FaceSurface::curvature(double u, double v) const {
  const std::optional<geom::Vec3> n = normal(u, v);
  if (!n) return std::nullopt;
  try {
    GeomLProp_SLProps props(surface, u, v, 2, 1e-12);
    if (!props.IsNormalDefined() || !props.IsCurvatureDefined()) return std::nullopt;
    // Open CASCADE's curvatures are positive where the surface bends towards its normal
    // (D1U x D1V); ours where it bends away from the face's outward normal `n`.
    const gp_Dir& own = props.Normal();
    const double sign = own.X() * n->x + own.Y() * n->y + own.Z() * n->z > 0 ? -1.0 : 1.0;
    gp_Dir max_dir, min_dir;
    props.CurvatureDirections(max_dir, min_dir);
    core::Curvature c;
    const double k_max = sign * props.MaxCurvature(), k_min = sign * props.MinCurvature();
    const geom::Vec3 d_max{max_dir.X(), max_dir.Y(), max_dir.Z()}, d_min{min_dir.X(), min_dir.Y(), min_dir.Z()};
    const bool in_order = k_max >= k_min;
    c.k1 = in_order ? k_max : k_min;
    c.k2 = in_order ? k_min : k_max;
    c.d1 = in_order ? d_max : d_min;
    c.d2 = in_order ? d_min : d_max;
    if (!std::isfinite(c.k1) || !std::isfinite(c.k2)) return std::nullopt;
    return c;
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
}

std::optional<FaceSurface> face_surface(const TopoDS_Face& face) {
  // The one-argument form returns the surface with the face's location applied.
  Handle(Geom_Surface) s = BRep_Tool::Surface(face);
  if (s.IsNull()) return std::nullopt;
  return FaceSurface{s, face.Orientation() == TopAbs_REVERSED};
}

}  // namespace cs::cad
