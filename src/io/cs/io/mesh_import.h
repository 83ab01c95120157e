#pragma once
// Triangle meshes from files through assimp (OBJ, STL, PLY, glTF, FBX, OFF, 3DS, ...).
#include <filesystem>

#include <cs/geom/triangle_mesh.h>

namespace cs::io {

// All meshes of the file, with their node transforms applied, merged into one mesh of
// triangles (polygons are triangulated; points and lines dropped). Normals come from the
// file, or are computed smooth when it has none. Throws IoError naming the file and the
// problem (missing, unreadable, no triangles, more than 2^32 - 1 vertices, non-finite data).
[[nodiscard]] geom::TriangleMesh import_mesh(const std::filesystem::path& file);

}  // namespace cs::io
