#pragma once
// Triangle meshes from files through assimp (OBJ, STL, PLY, OFF, glTF 2.0, 3MF, FBX, 3DS, ...).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <cs/core/math.h>
#include <cs/geom/triangle_mesh.h>

#include "cs/io/read_policy.h"

namespace cs::io {

struct MeshImportOptions {
  // For meshes without normals: the crease angle of the angle-weighted smooth normals
  // (radians; geom::smooth_normals). Edges sharper than this stay sharp.
  double crease = core::radians(40);
  // Told about what was skipped or repaired while the rest loads (degenerate triangles, the
  // errors assimp's readers recovered from); may be empty.
  std::function<void(const std::string&)> warning;
  // Told the fraction done (0..1) while the file is read and its normals computed; may be empty.
  std::function<void(double)> progress;
  // The memory budget of the read and whether the model may refer to files outside its folder.
  ReadPolicy policy;
};

// Every mesh of the file as a separate object, with its node transforms applied (normals
// by the inverse transpose), polygons triangulated, points and lines dropped, coincident
// vertices welded, degenerate (zero-area) triangles dropped. The file's normals are kept where it has them. Throws IoError naming
// the file and the problem (missing, unreadable, no triangles, more than 2^32 - 1 vertices
// in a mesh, non-finite data, a reference outside the model's folder). assimp runs in a child
// process (io::read_isolated): a crash, a hang or an allocation past the budget in it is an
// IoError here.
[[nodiscard]] std::vector<geom::TriangleMesh> import_meshes(const std::filesystem::path& file,
                                                           const MeshImportOptions& options = {});

}  // namespace cs::io
