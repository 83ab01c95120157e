#pragma once
// An indexed triangle mesh (32-bit indices), single precision as renderers want it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <cs/core/curvature.h>

#include "cs/geom/ray.h"

namespace cs::geom {

struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // per vertex, unit; empty: flat shading only
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
  std::optional<glm::vec3> colour;     // the file's colour (linear RGB), tints the base colour
  // Per vertex: the curvature tensor (geom/mesh_curvature.h), or empty where nobody asked
  // for curvature yet (renderers estimate it then).
  std::vector<core::CurvatureTensor> curvature;

  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
  [[nodiscard]] Bounds bounds() const;
};

// Empty if the mesh can be rendered, else one line naming the problem (no triangles, an
// index out of range, a non-finite position or normal, normals of the wrong count).
[[nodiscard]] std::string validate(const TriangleMesh& mesh);

// Merges vertices with bit-identical positions (and normals, where the mesh has them) and
// renumbers the indices; keeps the first of each. Linear time (a hash table), so that a
// 10-million-triangle STL of 30 million corners welds in seconds.
void weld_vertices(TriangleMesh& mesh);

// Area-weighted vertex normals from the faces (for meshes that come without normals).
void compute_vertex_normals(TriangleMesh& mesh);

// A UV sphere with `stacks` x `slices` quads and exact per-vertex normals.
[[nodiscard]] TriangleMesh tessellate_sphere(const Vec3& centre, double radius, int stacks,
                                             int slices);

// A closed torus about the z axis (major radius R, minor r): `rings` x `sides` quads on the
// parameter grid, welded (no seam), with exact per-vertex normals.
[[nodiscard]] TriangleMesh tessellate_torus(double major, double minor, int rings, int sides);

}  // namespace cs::geom
