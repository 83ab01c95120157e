#include "test_parts.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Geom_BezierCurve.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Circ.hxx>
#include <gp_Pnt.hxx>

namespace cs::test {
namespace fs = std::filesystem;
namespace {

fs::path write_brep(const TopoDS_Shape& shape, const fs::path& file) {
  if (!BRepTools::Write(shape, file.c_str())) throw std::runtime_error("cannot write " + file.string());
  return file;
}

TopoDS_Edge segment(const gp_Pnt& a, const gp_Pnt& b) { return BRepBuilderAPI_MakeEdge(a, b); }
TopoDS_Edge arc(const gp_Pnt& a, const gp_Pnt& m, const gp_Pnt& b) {
  return BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(a, m, b).Value());
}

}  // namespace

fs::path write_profile_shell(const fs::path& dir) {
  const double s = std::sqrt(0.5);
  // Arc 1 (r = 1, centre (2, 1)) in two halves from (2, 0) to (3, 1); then arc 2 (r = 2,
  // centre (1, 1)) from (3, 1) through 45 degrees; then a tangent line; then a 45-degree kink.
  const gp_Pnt p0(0, 0, 0), p1(1, 0, 0), p2(2, 0, 0);
  const auto on_arc1 = [](double deg) { const double t = deg * M_PI / 180; return gp_Pnt(2 + std::sin(t), 1 - std::cos(t), 0); };
  const auto on_arc2 = [](double deg) { const double t = deg * M_PI / 180; return gp_Pnt(1 + 2 * std::cos(t), 1 + 2 * std::sin(t), 0); };
  const gp_Pnt q0 = on_arc1(0), q1 = on_arc1(45), q2 = on_arc1(90);  // q2 = (3, 1)
  const gp_Pnt r1 = on_arc2(45);  // arc 2 from 0 to 45 degrees: tangent there is (-s, s)
  const gp_Pnt l1(r1.X() - s, r1.Y() + s, 0);  // the tangent line, length 1
  const gp_Pnt k1(l1.X() - 1, l1.Y(), 0);       // then turn by 45 degrees: direction (-1, 0)
  BRepBuilderAPI_MakeWire wire;
  wire.Add(segment(p0, p1));
  wire.Add(segment(p1, p2));
  wire.Add(arc(q0, on_arc1(22.5), q1));
  wire.Add(arc(q1, on_arc1(67.5), q2));
  wire.Add(arc(q2, on_arc2(22.5), r1));
  wire.Add(segment(r1, l1));
  wire.Add(segment(l1, k1));
  if (!wire.IsDone()) throw std::runtime_error("profile wire");
  const TopoDS_Shape shell = BRepPrimAPI_MakePrism(wire.Wire(), gp_Vec(0, 0, 1)).Shape();
  return write_brep(shell, dir / "profile.brep");
}

fs::path write_sphere(const fs::path& dir, double r) {
  return write_brep(BRepPrimAPI_MakeSphere(r).Shape(), dir / "sphere.brep");
}

fs::path write_torus(const fs::path& dir, double R, double r) {
  return write_brep(BRepPrimAPI_MakeTorus(R, r).Shape(), dir / "torus.brep");
}

fs::path write_cone(const fs::path& dir, double r_bottom, double r_top, double height) {
  return write_brep(BRepPrimAPI_MakeCone(r_bottom, r_top, height).Shape(), dir / "cone.brep");
}

fs::path write_cylinder(const fs::path& dir, double r, double height) {
  return write_brep(BRepPrimAPI_MakeCylinder(r, height).Shape(), dir / "cylinder.brep");
}

fs::path write_box(const fs::path& dir, double dx, double dy, double dz) {
  return write_brep(BRepPrimAPI_MakeBox(dx, dy, dz).Shape(), dir / "box.brep");
}

fs::path write_uneven_bezier_face(const fs::path& dir) {
  TColgp_Array1OfPnt poles(1, 3);
  poles(1) = gp_Pnt(0, 0, 0), poles(2) = gp_Pnt(0.1, 0, 0), poles(3) = gp_Pnt(1, 0, 0);
  const TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(Handle(Geom_BezierCurve)(new Geom_BezierCurve(poles)));
  return write_brep(BRepPrimAPI_MakePrism(edge, gp_Vec(0, 0, 1)).Shape(), dir / "bezier_face.brep");
}

fs::path write_coloured_box_step(const fs::path& dir) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 2, 3).Shape();
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
  const TDF_Label label = shapes->AddShape(box, false);
  colours->SetColor(label, Quantity_Color(0.8, 0.2, 0.1, Quantity_TOC_RGB), XCAFDoc_ColorSurf);
  const TopoDS_Shape first_face = TopExp_Explorer(box, TopAbs_FACE).Current();
  const TDF_Label face_label = shapes->AddSubShape(label, first_face);
  colours->SetColor(face_label, Quantity_Color(0.1, 0.3, 0.9, Quantity_TOC_RGB), XCAFDoc_ColorSurf);
  STEPCAFControl_Writer writer;
  writer.SetColorMode(true);
  const fs::path file = dir / "coloured_box.step";
  if (!writer.Transfer(doc, STEPControl_AsIs) || writer.Write(file.c_str()) != IFSelect_RetDone)
    throw std::runtime_error("cannot write " + file.string());
  doc->Close();
  return file;
}

fs::path write_point_only_step(const fs::path& dir) {
  STEPControl_Writer writer;
  writer.Transfer(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)).Shape(), STEPControl_AsIs);
  const fs::path file = dir / "point_only.step";
  if (writer.Write(file.c_str()) != IFSelect_RetDone) throw std::runtime_error("cannot write " + file.string());
  return file;
}

}  // namespace cs::test
