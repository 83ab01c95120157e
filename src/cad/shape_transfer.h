#pragma once
// A CAD file's shapes and colours as bytes: what the child process that reads the file sends
// back (io::read_isolated), so that this process never parses the file itself. The shapes go
// as Open CASCADE's binary BRep (exact geometry and topology, shared sub-shapes kept, the
// faces' triangulations with their (u, v) nodes); each colour as its shape's index among
// all the sub-shapes (TopExp::MapShapes, every level: compounds of an assembly too), which
// the same traversal finds again in the shapes read back. Private to src/cad.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <TopoDS_Shape.hxx>
#include <glm/vec3.hpp>

namespace cs::cad {

using ShapeColours = std::vector<std::pair<TopoDS_Shape, glm::vec3>>;
// What BRepMesh made a part's triangulations with (CadModel::Impl::mesh).
struct MeshedWith {
  double deflection = 0;
  double angular_deflection = 0;
  bool control_surface_deflection = false;
  bool operator==(const MeshedWith&) const = default;
};

struct PackedShapes {
  TopoDS_Shape shape;
  ShapeColours colours;
  std::optional<MeshedWith> meshed_with;  // what the faces' triangulations were made with
};

[[nodiscard]] std::string pack_shapes(const PackedShapes& shapes);

// Throws std::runtime_error on bytes that pack_shapes did not write.
[[nodiscard]] PackedShapes unpack_shapes(const std::string& bytes);

}  // namespace cs::cad
