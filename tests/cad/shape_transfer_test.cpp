// What the child that reads a CAD file sends back (src/cad/shape_transfer.h): the shapes,
// their triangulations and every colour, on whatever level it sits, found again on the
// shapes read back.
#include "shape_transfer.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

namespace cs::cad {
namespace {

TEST(ShapeTransfer, ShapesTriangulationsAndColoursOnEveryLevelComeBack) {
  // An assembly as XDE gives it: a compound of free shapes, one of them a compound of two
  // boxes (coloured as a whole), a solid coloured and a face coloured.
  BRep_Builder builder;
  TopoDS_Compound pair, all;
  builder.MakeCompound(pair);
  builder.MakeCompound(all);
  const TopoDS_Shape a = BRepPrimAPI_MakeBox(1, 1, 1).Shape(), b = BRepPrimAPI_MakeBox(gp_Pnt(2, 0, 0), 1, 2, 3).Shape();
  builder.Add(pair, a);
  builder.Add(pair, b);
  const TopoDS_Shape c = BRepPrimAPI_MakeBox(gp_Pnt(5, 0, 0), 1, 1, 1).Shape();
  builder.Add(all, pair);
  builder.Add(all, c);
  BRepMesh_IncrementalMesh mesher(all, 0.1);
  const TopoDS_Shape face_of_b = TopExp_Explorer(b, TopAbs_FACE).Current();
  PackedShapes sent{all, {{pair, {1, 0, 0}}, {TopExp_Explorer(c, TopAbs_SOLID).Current(), {0, 0, 1}}, {face_of_b, {0, 1, 0}}},
                    MeshedWith{0.1, 0.5, false}};
  const PackedShapes got = unpack_shapes(pack_shapes(sent));

  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(got.shape, TopAbs_FACE, faces);
  ASSERT_EQ(faces.Extent(), 18);
  for (int f = 1; f <= faces.Extent(); ++f) {
    TopLoc_Location loc;
    EXPECT_FALSE(BRep_Tool::Triangulation(TopoDS::Face(faces(f)), loc).IsNull()) << "face " << f;
  }
  ASSERT_TRUE(got.meshed_with);
  EXPECT_EQ(*got.meshed_with, (MeshedWith{0.1, 0.5, false}));
  ASSERT_EQ(got.colours.size(), 3u);
  // The compound: the two boxes' 12 faces; the solid: 6; the face: itself, of box b.
  const auto face_count = [](const TopoDS_Shape& s) {
    TopTools_IndexedMapOfShape m;
    TopExp::MapShapes(s, TopAbs_FACE, m);
    return m.Extent();
  };
  EXPECT_EQ(got.colours[0].first.ShapeType(), TopAbs_COMPOUND);
  EXPECT_EQ(face_count(got.colours[0].first), 12);
  EXPECT_EQ(got.colours[0].second, glm::vec3(1, 0, 0));
  EXPECT_EQ(got.colours[1].first.ShapeType(), TopAbs_SOLID);
  EXPECT_EQ(face_count(got.colours[1].first), 6);
  EXPECT_EQ(got.colours[2].first.ShapeType(), TopAbs_FACE);
  EXPECT_EQ(got.colours[2].second, glm::vec3(0, 1, 0));
  // The face is the one of box b: the faces' order is the same on both sides.
  TopTools_IndexedMapOfShape sent_faces;
  TopExp::MapShapes(all, TopAbs_FACE, sent_faces);
  EXPECT_EQ(faces.FindIndex(got.colours[2].first), sent_faces.FindIndex(face_of_b));
}

TEST(ShapeTransfer, BytesCutShortOrNotOursAreRefused) {
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  builder.Add(all, BRepPrimAPI_MakeBox(1, 1, 1).Shape());
  const std::string bytes = pack_shapes({all, {{all, {1, 1, 1}}}, std::nullopt});
  EXPECT_FALSE(unpack_shapes(bytes).meshed_with);
  for (const std::size_t cut : {std::size_t{0}, std::size_t{10}, bytes.size() - 1})
    EXPECT_THROW((void)unpack_shapes(bytes.substr(0, cut)), std::exception) << cut;
  EXPECT_THROW((void)unpack_shapes(bytes + "x"), std::runtime_error);
}

}  // namespace
}  // namespace cs::cad
