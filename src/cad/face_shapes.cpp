// Each face's extreme curvatures and draft classes from its B-rep, over its triangulation.
#include <algorithm>
#include <cmath>

#include <BRep_Tool.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Poly_Triangulation.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <glm/geometric.hpp>

#include <cs/core/curvature.h>

#include "cad_impl.h"
#include "surface_normals.h"

namespace cs::cad {
namespace {

void take_curvature(FaceShape& f, const std::optional<core::Curvature>& c) {
  if (!c) return;
  f.k1_max = std::isnan(f.k1_max) ? c->k1 : std::max(f.k1_max, c->k1);
  f.k2_min = std::isnan(f.k2_min) ? c->k2 : std::min(f.k2_min, c->k2);
  f.min_radius = std::min(f.min_radius, core::value(*c, core::CurvatureQuantity::Radius));
}

}  // namespace

std::string surface_type(const TopoDS_Face& face) {
  const std::optional<FaceSurface> surface = face_surface(face);
  if (!surface) return "none";  // one word still: the continuity table's rows have fixed columns
  switch (GeomAdaptor_Surface(surface->surface).GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "bezier";
    case GeomAbs_BSplineSurface: return "bspline";
    case GeomAbs_SurfaceOfRevolution: return "revolution";
    case GeomAbs_SurfaceOfExtrusion: return "extrusion";
    case GeomAbs_OffsetSurface: return "offset";
    default: return "other";
  }
}

std::vector<FaceShape> CadModel::face_shapes(const FaceShapeOptions& options) const {
  const Impl& impl = *impl_;
  bool meshed = true;
  for (Standard_Integer i = 1; i <= impl.faces.Extent() && meshed; ++i) {
    TopLoc_Location loc;
    meshed = !BRep_Tool::Triangulation(TopoDS::Face(impl.faces(i)), loc).IsNull();
  }
  if (!meshed) (void)tessellate({});
  std::vector<FaceShape> out;
  for (Standard_Integer i = 1; i <= impl.faces.Extent(); ++i) {
    const TopoDS_Face& face = TopoDS::Face(impl.faces(i));
    FaceShape f;
    f.face = i;
    const std::optional<FaceSurface> surface = face_surface(face);
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    f.surface = surface_type(face);
    if (!surface || tri.IsNull() || !tri->HasUVNodes()) {
      out.push_back(f);
      continue;
    }
    const gp_Trsf to_world = loc.Transformation();
    for (Standard_Integer n = 1; n <= tri->NbNodes(); ++n) {
      const gp_Pnt2d uv = tri->UVNode(n);
      take_curvature(f, surface->curvature(uv.X(), uv.Y()));
    }
    for (Standard_Integer t = 1; t <= tri->NbTriangles(); ++t) {
      Standard_Integer a = 0, b = 0, c = 0;
      tri->Triangle(t).Get(a, b, c);
      const gp_Pnt pa = tri->Node(a).Transformed(to_world), pb = tri->Node(b).Transformed(to_world),
                   pc = tri->Node(c).Transformed(to_world);
      const double area = 0.5 * gp_Vec(pa, pb).Crossed(gp_Vec(pa, pc)).Magnitude();
      f.area += area;
      const gp_XY centre = (tri->UVNode(a).XY() + tri->UVNode(b).XY() + tri->UVNode(c).XY()) / 3.0;
      take_curvature(f, surface->curvature(centre.X(), centre.Y()));
      if (const auto n = surface->normal(centre.X(), centre.Y())) {
        const double draft = core::draft_angle(*n, options.pull);
        f.draft_min = std::isnan(f.draft_min) ? draft : std::min(f.draft_min, draft);
        f.draft_max = std::isnan(f.draft_max) ? draft : std::max(f.draft_max, draft);
        f.draft_share[static_cast<int>(core::draft_class(draft, options.draft_angle))] += area;
      }
    }
    if (f.area > 0)
      for (double& share : f.draft_share) share /= f.area;
    out.push_back(f);
  }
  return out;
}

}  // namespace cs::cad
