#pragma once
// Flow on surfaces (paper Fig. 1c, 2, 11): a tangential field on a triangle mesh and lines
// traced on the mesh across its triangles.
//
// The field is given per vertex (or a 3D field sampled at the vertices) and interpolated
// linearly inside each triangle, then projected onto the triangle's plane, so it is always
// tangential. A line walks in the surface: each step goes a fixed length along the
// midpoint direction, and where it reaches an edge it continues in the neighbouring
// triangle, its direction turned into that triangle's plane. It ends at the mesh's
// boundary (domain-exit), where the field vanishes (stagnation), or at the length or step
// limit.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <cs/geom/triangle_mesh.h>

#include "cs/flow/even_seeding.h"
#include "cs/flow/integrate.h"

namespace cs::flow {

// A point on the mesh: its triangle and barycentric coordinates.
struct MeshPoint {
  std::uint32_t triangle = 0;
  Vec3 bary{1.0 / 3};
};

class SurfaceField {
 public:
  // `vectors`: one per vertex of `mesh` (which should be welded, so triangles share edges).
  // Throws std::invalid_argument for a wrong count, non-finite vectors or an empty mesh.
  SurfaceField(std::shared_ptr<const geom::TriangleMesh> mesh, std::vector<Vec3> vectors);
  // `field` at time t sampled at the vertices; where it is undefined there (a masked body
  // the mesh bounds, say) it is sampled up to 4 steps of `offset` off the surface along the
  // vertex normal, either way, else taken as zero. offset 0: 0.5% of the mesh's diagonal.
  static SurfaceField sampled(std::shared_ptr<const geom::TriangleMesh> mesh, const VectorField& field, double t,
                              double offset = 0);

  [[nodiscard]] const geom::TriangleMesh& mesh() const { return *mesh_; }
  // The nearest point of the mesh to p (nullopt for a mesh without triangles).
  [[nodiscard]] std::optional<MeshPoint> locate(const Vec3& p) const;
  [[nodiscard]] Vec3 position(const MeshPoint& m) const;
  // The tangential field at m: interpolated, projected onto the triangle's plane.
  [[nodiscard]] Vec3 at(const MeshPoint& m) const;
  [[nodiscard]] Vec3 normal(std::uint32_t triangle) const { return normals_[triangle]; }
  // The triangle across edge e (opposite corner e) of `triangle`, or -1 at the boundary.
  [[nodiscard]] std::int64_t neighbour(std::uint32_t triangle, int e) const { return neighbours_[3 * triangle + e]; }
  [[nodiscard]] double diagonal() const { return diagonal_; }

 private:
  void build();
  std::shared_ptr<const geom::TriangleMesh> mesh_;
  std::vector<Vec3> vectors_;
  std::vector<Vec3> normals_;             // per triangle, unit (zero for degenerate ones)
  std::vector<std::int64_t> neighbours_;  // 3 per triangle
  double diagonal_ = 0;
  // A uniform grid of triangle bounding boxes, for locate().
  geom::Bounds grid_box_;
  glm::ivec3 grid_dims_{1};
  std::vector<std::vector<std::uint32_t>> grid_;
};

struct SurfaceTraceOptions {
  double step = 0;        // length of a step; 0: 1/500 of the mesh's diagonal
  double max_length = 0;  // per direction; 0: 2 diagonals
  int max_steps = 20000;  // per direction
  Direction direction = Direction::Both;
  double stagnation_speed = 1e-10;
  std::function<void(double)> progress;  // trace_all_on_surface: as IntegrationOptions::progress
};

// One line from the mesh point nearest `seed`.
[[nodiscard]] FieldLine trace_on_surface(const SurfaceField& field, const Vec3& seed, const SurfaceTraceOptions& options);
// One line per seed, in parallel (TBB); the result does not depend on the thread count.
[[nodiscard]] std::vector<FieldLine> trace_all_on_surface(const SurfaceField& field, const std::vector<Vec3>& seeds,
                                                          const SurfaceTraceOptions& options);
// n points on the mesh, uniformly by area, reproducible from `seed`.
[[nodiscard]] std::vector<Vec3> random_on_surface(const geom::TriangleMesh& mesh, int n, std::uint64_t seed);
// Evenly spaced lines on the surface (Jobard-Lefer with distances measured in 3D, which on
// a surface is the geodesic distance for separations small against its curvature).
[[nodiscard]] std::vector<FieldLine> evenly_spaced_on_surface(const SurfaceField& field, const SurfaceTraceOptions& options,
                                                              const EvenSpacing& spacing);

}  // namespace cs::flow
