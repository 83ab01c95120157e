#pragma once
// Before assimp reads a mesh: formats whose headers say how much follows (OFF's counts, a
// binary glTF's lengths) are checked against the file, and an ASCII STL must end where STL
// ends, so that a file cut short or a count that lies is named in the user's terms instead of
// crashing assimp's reader or reaching it as its own words. (PLY has its own walk:
// ply_check.h; binary STL its own reader.)
#include <filesystem>

#include "cs/io/read_policy.h"

namespace cs::io {

// By the file's extension (.off, .glb, .stl); other files pass. Throws IoError naming the
// file: "OFF ends after 2 of its 4 vertices", "OFF face 0 names vertex 7, the file has 3", "binary glTF header says
// 2147483648 bytes; the file has 1000", "binary glTF ends inside its JSON chunk",
// "truncated ASCII STL (it does not end with 'endsolid')".
void check_mesh_header(const std::filesystem::path& file, const ReadPolicy& policy);

}  // namespace cs::io
