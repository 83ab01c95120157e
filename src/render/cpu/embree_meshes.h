#pragma once
// The scene's triangle meshes in an Embree BVH. Embree stays inside this file pair.
#include <memory>
#include <optional>
#include <vector>

#include <cs/geom/exact_normals.h>
#include <cs/geom/ray.h>
#include <cs/geom/triangle_mesh.h>

namespace cs::render {

class EmbreeMeshes {
 public:
  // Builds one BVH over all meshes; throws std::runtime_error if Embree fails. The meshes
  // must outlive this object (their buffers are shared, not copied).
  EmbreeMeshes(const std::vector<geom::TriangleMesh>& meshes, bool flat_normals);
  ~EmbreeMeshes();
  EmbreeMeshes(const EmbreeMeshes&) = delete;
  EmbreeMeshes& operator=(const EmbreeMeshes&) = delete;

  struct MeshHit {
    geom::SurfaceHit hit;
    unsigned mesh = 0, triangle = 0;
    double u = 0, v = 0;  // barycentric weights of the triangle's second and third vertex
  };
  // The nearest hit in (t_min, t_max); thread-safe.
  [[nodiscard]] std::optional<MeshHit> intersect(const geom::Ray& ray, double t_min, double t_max) const;
  // The nearest hits of `count` (up to kPacket) rays at once, out[i] in (0, t_max[i]): one
  // Embree packet, faster than one ray at a time where they are coherent (a tile of primary
  // rays); thread-safe.
  // 16: rtcIntersect16, about 5% faster than 8 on the 10M-triangle body on an AVX-512 CPU
  // (docs/benchmarks.md); Embree splits it where the CPU is narrower.
  static constexpr int kPacket = 16;
  void intersect_packet(const geom::Ray* rays, const double* t_max, int count, std::optional<MeshHit>* out) const;
  // The normal where `ray` meets the plane of the given triangle, interpolated with the
  // barycentric coordinates there even outside the triangle: what a GPU's helper pixel
  // computes for a derivative. nullopt if the ray runs parallel to the plane. `plane_t`: where
  // the ray meets that plane (the helper pixel's point).
  // With `exact`, the normal comes from exact->normal at those barycentric coordinates
  // where it has one.
  [[nodiscard]] std::optional<geom::Vec3> extrapolated_normal(unsigned mesh, unsigned triangle,
                                                              const geom::Ray& ray,
                                                              const geom::ExactNormals* exact = nullptr,
                                                              double* plane_t = nullptr) const;
  [[nodiscard]] bool empty() const { return meshes_.empty(); }

 private:
  // A hit from Embree's: the shading normal (interpolated, or the face's) and where.
  [[nodiscard]] MeshHit mesh_hit(unsigned mesh, unsigned triangle, float u, float v, const geom::Vec3& face_normal,
                                 float t) const;
  struct Handles;
  std::unique_ptr<Handles> handles_;
  const std::vector<geom::TriangleMesh>& meshes_;
  bool flat_normals_;
};

}  // namespace cs::render
