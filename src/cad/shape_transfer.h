#pragma once
// A CAD file's shapes and colours as bytes: what the child process that reads the file sends
// back (io::read_isolated), so that this process never parses the file itself. The shapes go
// as Open CASCADE's binary BRep (exact geometry and topology, shared sub-shapes kept, the
// faces' triangulations with their (u, v) nodes); each
// colour as its shape's kind and index among the shapes of that kind, which the same
// traversal finds again in the shapes read back. Private to src/cad.
#include <string>
#include <utility>
#include <vector>

#include <TopoDS_Shape.hxx>
#include <glm/vec3.hpp>

namespace cs::cad {

using ShapeColours = std::vector<std::pair<TopoDS_Shape, glm::vec3>>;

[[nodiscard]] std::string pack_shapes(const TopoDS_Shape& shape, const ShapeColours& colours);

// Throws std::runtime_error on bytes that pack_shapes did not write.
void unpack_shapes(const std::string& bytes, TopoDS_Shape& shape, ShapeColours& colours);

}  // namespace cs::cad
