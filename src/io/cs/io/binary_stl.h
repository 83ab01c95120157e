#pragma once
// Binary STL, read as it streams and welded as it is read. assimp's reader holds three
// unshared corners (positions and facet normals) per facet before anything can be welded:
// about 200 bytes a triangle at the peak on a 10-million-triangle file. Reading it here
// keeps the peak near the welded mesh itself (docs/benchmarks.md, "Loading a big STL").
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>

#include <cs/geom/triangle_mesh.h>

namespace cs::io {

// The triangle count of a binary STL: the file's size is exactly 84 + 50 x the count in its
// header. nullopt for anything else (an ASCII STL, or a file that is neither); throws IoError
// for a file too short to be either, or one whose size and count disagree and that does not
// start as ASCII STL does ("solid").
[[nodiscard]] std::optional<std::uint32_t> binary_stl_triangles(const std::filesystem::path& file);

struct BinaryStl {
  geom::TriangleMesh mesh;  // welded positions and indices; no normals (the facets' are per facet)
  std::size_t degenerate = 0;  // zero-area facets, left out
};

// Reads a binary STL of `triangles` facets (binary_stl_triangles). Throws IoError naming the
// file and the facet for a non-finite coordinate, or where the file ends early.
// `progress` is told the fraction read (0..1); may be empty.
[[nodiscard]] BinaryStl read_binary_stl(const std::filesystem::path& file, std::uint32_t triangles,
                                        const std::function<void(double)>& progress = {});

}  // namespace cs::io
