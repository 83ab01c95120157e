#pragma once
// What a CadModel holds: the shape and the maps over its faces and edges. Private to src/cad.
#include <optional>
#include <string>
#include <vector>

#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <glm/vec3.hpp>

#include "cs/cad/cad_model.h"
#include "shape_transfer.h"

namespace cs::cad {

struct CadModel::Impl {
  std::filesystem::path file;
  TopoDS_Shape shape;
  TopTools_IndexedMapOfShape solids, faces, edges;  // 1-based, edges without degenerate ones
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  std::vector<std::optional<glm::vec3>> face_colour;  // per face index - 1, from XDE
  std::vector<int> face_solid;  // per face index - 1: 1-based solid, 0 for a free face
  geom::Bounds bounds;
  std::vector<std::string> warnings;
  // What the faces' triangulations were made with; nullopt: not tessellated. The child that
  // reads the file tessellates it at the defaults, so that meshing never meets a hostile
  // shape's geometry first here.
  std::optional<MeshedWith> meshed_with;

  // Fills the maps from `shape`; throws IoError if there are no faces.
  void index();
  // The parameters tessellate(options) meshes with; throws on options it refuses.
  [[nodiscard]] MeshedWith mesh_parameters(const TessellationOptions& options) const;
  // Triangulates the faces with BRepMesh at `with`, unless they already are; on its threads
  // or (in a reader's child, forked from a process whose thread pools may be mid-task) on
  // this one.
  void mesh(const MeshedWith& with, bool in_parallel = true);
  [[nodiscard]] double diagonal() const { return 2 * bounds.radius(); }
};

// The type of a face's surface, as FaceShape::surface names it (plane, cylinder, ...); empty
// where the face has none. Shared by face_shapes and the edge reports' `surfaces`.
[[nodiscard]] std::string surface_type(const TopoDS_Face& face);

}  // namespace cs::cad
