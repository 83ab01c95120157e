// Edge continuity: how two faces meet along their common edge, measured at sample points.
#include <algorithm>
#include <cmath>

#include <BRepAdaptor_Curve.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <Geom2d_Curve.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include "cad_impl.h"

namespace cs::cad {
namespace {

struct SideProperties {
  gp_Pnt point;
  gp_Dir normal;
  gp_Vec du, dv, duu, dvv, duv;
};

// The surface of `face` where the edge's parameter is t, through the edge's curve on it.
std::optional<SideProperties> side_at(const TopoDS_Edge& edge, const TopoDS_Face& face, double t) {
  Standard_Real first = 0, last = 0;
  const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  if (pcurve.IsNull() || surface.IsNull()) return std::nullopt;
  const gp_Pnt2d uv = pcurve->Value(t);
  GeomLProp_SLProps props(surface, uv.X(), uv.Y(), 2, 1e-9);
  if (!props.IsNormalDefined()) return std::nullopt;
  SideProperties s{props.Value(), props.Normal(), props.D1U(), props.D1V(), props.D2U(), props.D2V(), props.DUV()};
  if (face.Orientation() == TopAbs_REVERSED) s.normal.Reverse();
  return s;
}

// The normal curvature of a side in the tangent direction d (unit, in its tangent plane),
// taking `normal` as the side's normal: II(d, d) / I(d, d) with d = a Su + b Sv.
double normal_curvature(const SideProperties& s, const gp_Vec& d, const gp_Vec& normal) {
  const double e = s.du.Dot(s.du), f = s.du.Dot(s.dv), g = s.dv.Dot(s.dv);
  const double r1 = d.Dot(s.du), r2 = d.Dot(s.dv);
  const double det = e * g - f * f;
  if (!(std::abs(det) > 0)) return 0;
  const double a = (g * r1 - f * r2) / det, b = (e * r2 - f * r1) / det;
  const gp_Vec in_plane = a * s.du + b * s.dv;
  const double len2 = in_plane.SquareMagnitude();
  if (!(len2 > 0)) return 0;
  return (a * a * s.duu.Dot(normal) + 2 * a * b * s.duv.Dot(normal) + b * b * s.dvv.Dot(normal)) / len2;
}

// Faces of `edge`, each once, as 1-based face indices.
std::vector<Standard_Integer> faces_of(const CadModel::Impl& impl, const TopoDS_Shape& edge,
                                       std::vector<TopoDS_Face>& faces) {
  std::vector<Standard_Integer> ids;
  const Standard_Integer k = impl.edge_faces.FindIndex(edge);
  if (k == 0) return ids;
  for (const TopoDS_Shape& f : impl.edge_faces(k)) {
    const Standard_Integer id = impl.faces.FindIndex(f);
    if (id == 0 || std::find(ids.begin(), ids.end(), id) != ids.end()) continue;
    ids.push_back(id);
    faces.push_back(TopoDS::Face(f));
  }
  return ids;
}

void measure(const TopoDS_Edge& edge, const TopoDS_Face& fa, const TopoDS_Face& fb, double diagonal,
             const ContinuityOptions& o, EdgeReport& r) {
  BRepAdaptor_Curve curve(edge);
  const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
  const double flat = 1.0 / diagonal;
  for (int k = 0; k < o.samples; ++k) {
    const double t = t0 + (k + 0.5) / o.samples * (t1 - t0);  // away from the vertices
    const auto a = side_at(edge, fa, t), b = side_at(edge, fb, t);
    if (!a || !b) continue;
    r.max_gap = std::max(r.max_gap, a->point.Distance(b->point));
    const gp_Vec na(a->normal), nb_raw(b->normal);
    const double cosine = std::clamp(na.Dot(nb_raw), -1.0, 1.0);
    // Unsigned: faces of an IGES shell need not be oriented alike.
    r.max_angle = std::max(r.max_angle, std::acos(std::abs(cosine)));
    const gp_Vec nb = cosine < 0 ? -nb_raw : nb_raw;
    gp_Pnt p;
    gp_Vec tangent;
    curve.D1(t, p, tangent);
    gp_Vec across = na.Crossed(tangent);
    if (across.Magnitude() <= 1e-12) continue;
    across.Normalize();
    const double ka = normal_curvature(*a, across, na), kb = normal_curvature(*b, across, nb);
    const double jump = std::abs(ka - kb) / std::max({std::abs(ka), std::abs(kb), flat});
    r.max_curvature_jump = std::max(r.max_curvature_jump, jump);
  }
  if (r.max_angle > o.g1_angle) r.continuity = EdgeClass::G0;
  else if (r.max_curvature_jump > o.g2_curvature) r.continuity = EdgeClass::G1;
  else r.continuity = EdgeClass::G2;
}

std::string curve_type(GeomAbs_CurveType t) {
  switch (t) {
    case GeomAbs_Line: return "line";
    case GeomAbs_Circle: return "circle";
    case GeomAbs_Ellipse: return "ellipse";
    case GeomAbs_Hyperbola: return "hyperbola";
    case GeomAbs_Parabola: return "parabola";
    case GeomAbs_BezierCurve: return "bezier";
    case GeomAbs_BSplineCurve: return "bspline";
    case GeomAbs_OffsetCurve: return "offset";
    default: return "other";
  }
}

core::Vec3 vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }

// Where the edge is, so that a person can find it on the part: its ends, and its midpoint by
// arc length (not the parameter's middle, which a B-spline's uneven speed moves off centre).
// A curve that fails to evaluate leaves them NaN and its class as measured.
void locate(const BRepAdaptor_Curve& curve, EdgeReport& r) {
  r.curve = curve_type(curve.GetType());
  try {
    const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
    r.start = vec(curve.Value(t0));
    r.end = vec(curve.Value(t1));
    const GCPnts_AbscissaPoint half(curve, r.length / 2, t0);
    r.midpoint = vec(curve.Value(half.IsDone() ? half.Parameter() : 0.5 * (t0 + t1)));
  } catch (const Standard_Failure&) {
    r.start = r.end = r.midpoint = core::Vec3(NAN);
  }
}

}  // namespace

std::string to_string(EdgeClass c) {
  switch (c) {
    case EdgeClass::G0: return "G0";
    case EdgeClass::G1: return "G1";
    case EdgeClass::G2: return "G2";
    case EdgeClass::Boundary: return "boundary";
    case EdgeClass::Seam: return "seam";
    case EdgeClass::NonManifold: return "non-manifold";
  }
  return "?";
}

core::Rgb continuity_colour(EdgeClass c) {
  switch (c) {
    case EdgeClass::G0: return {0.9, 0.1, 0.1};          // red: a crease
    case EdgeClass::G1: return {1.0, 0.85, 0.0};         // yellow: tangent only
    case EdgeClass::G2: return {0.1, 0.8, 0.2};          // green: curvature continuous
    case EdgeClass::Boundary: return {0.2, 0.5, 1.0};    // blue: open
    case EdgeClass::Seam: return {0.6, 0.6, 0.6};        // grey
    case EdgeClass::NonManifold: return {0.9, 0.2, 0.9};  // magenta
  }
  return {1, 1, 1};
}

std::vector<EdgeReport> CadModel::continuity(const ContinuityOptions& o) const {
  if (!(o.g1_angle > 0 && o.g1_angle < core::kPi / 2)) throw std::invalid_argument("G1 angle tolerance must be between 0 and 90 degrees");
  if (!(o.g2_curvature > 0 && o.g2_curvature < 1e6)) throw std::invalid_argument("G2 curvature tolerance must be positive");
  if (o.samples < 1 || o.samples > 10000) throw std::invalid_argument("samples per edge must be between 1 and 10000");
  const Impl& impl = *impl_;
  std::vector<EdgeReport> out;
  for (Standard_Integer e = 1; e <= impl.edges.Extent(); ++e) {
    const TopoDS_Edge& edge = TopoDS::Edge(impl.edges(e));
    EdgeReport r;
    r.edge = e;
    std::vector<TopoDS_Face> faces;
    const std::vector<Standard_Integer> ids = faces_of(impl, edge, faces);
    r.faces.assign(ids.begin(), ids.end());
    try {
      BRepAdaptor_Curve curve(edge);
      r.length = GCPnts_AbscissaPoint::Length(curve);
      locate(curve, r);
      if (ids.size() > 2) {
        r.continuity = EdgeClass::NonManifold;
      } else if (ids.size() == 1 && BRep_Tool::IsClosed(edge, faces[0])) {
        r.continuity = EdgeClass::Seam;
        r.faces.push_back(ids[0]);  // the face meets itself: both sides are face ids[0]
      } else if (ids.size() == 2) {
        measure(edge, faces[0], faces[1], impl.diagonal(), o, r);
      } else {
        r.continuity = EdgeClass::Boundary;  // one face, or a free edge on none
      }
      for (const int f : r.faces) r.surfaces.push_back(surface_type(TopoDS::Face(impl.faces(f))));
    } catch (const Standard_Failure&) {
      r.continuity = EdgeClass::G0;  // an edge that cannot be evaluated is not smooth
      r.max_angle = core::kPi;
    }
    r.surfaces.resize(r.faces.size(), "other");  // where the failure came before them
    out.push_back(r);
  }
  return out;
}

std::vector<geom::Polyline> CadModel::edge_lines(const std::vector<EdgeReport>& edges, double deflection) const {
  std::vector<geom::Polyline> out;
  for (const EdgeReport& r : edges) {
    if (r.edge < 1 || r.edge > impl_->edges.Extent()) continue;
    geom::Polyline line;
    line.colour = continuity_colour(r.continuity);
    try {
      const BRepAdaptor_Curve curve(TopoDS::Edge(impl_->edges(r.edge)));
      const GCPnts_TangentialDeflection points(curve, 0.1, deflection);
      for (Standard_Integer i = 1; i <= points.NbPoints(); ++i) {
        const gp_Pnt p = points.Value(i);
        line.points.emplace_back(p.X(), p.Y(), p.Z());
      }
    } catch (const Standard_Failure&) {
      continue;
    }
    if (line.points.size() >= 2) out.push_back(std::move(line));
  }
  return out;
}

}  // namespace cs::cad
