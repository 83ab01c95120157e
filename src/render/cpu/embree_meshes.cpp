#include "embree_meshes.h"

#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace cs::render {

struct EmbreeMeshes::Handles {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Handles() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {
[[noreturn]] void fail(RTCDevice device, const char* what) {
  const RTCError e = device ? rtcGetDeviceError(device) : RTC_ERROR_UNKNOWN;
  throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                           std::to_string(static_cast<int>(e)) + ")");
}
}  // namespace

EmbreeMeshes::EmbreeMeshes(const std::vector<geom::TriangleMesh>& meshes, bool flat_normals)
    : handles_(std::make_unique<Handles>()), meshes_(meshes), flat_normals_(flat_normals) {
  if (meshes.empty()) return;
  handles_->device = rtcNewDevice(nullptr);
  if (!handles_->device) fail(nullptr, "creating a device");
  handles_->scene = rtcNewScene(handles_->device);
  // Watertight intersection: a ray through an edge shared by two triangles hits one of them.
  // Without it, rays through a tessellated sphere's diagonal edges slipped through to its back.
  rtcSetSceneFlags(handles_->scene, RTC_SCENE_FLAG_ROBUST);
  for (const geom::TriangleMesh& m : meshes) {
    RTCGeometry g = rtcNewGeometry(handles_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree reads 16 bytes at a time, so the last vertex needs padding: shared buffers
    // require the allocation to extend 4 bytes past the last float3. A vector of vec3 has
    // no such guarantee, so vertices are copied into an Embree-owned buffer.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          m.positions.size()));
    if (!v) fail(handles_->device, "allocating vertices");
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      v[3 * i] = m.positions[i].x;
      v[3 * i + 1] = m.positions[i].y;
      v[3 * i + 2] = m.positions[i].z;
    }
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices.data(), 0,
                               3 * sizeof(std::uint32_t), m.triangle_count());
    rtcCommitGeometry(g);
    rtcAttachGeometry(handles_->scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(handles_->scene);
  if (rtcGetDeviceError(handles_->device) != RTC_ERROR_NONE) fail(handles_->device, "building the BVH");
}

EmbreeMeshes::~EmbreeMeshes() = default;

std::optional<EmbreeMeshes::MeshHit> EmbreeMeshes::intersect(const geom::Ray& ray, double t_min,
                                                             double t_max) const {
  if (meshes_.empty()) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(ray.origin.x);
  rh.ray.org_y = static_cast<float>(ray.origin.y);
  rh.ray.org_z = static_cast<float>(ray.origin.z);
  rh.ray.dir_x = static_cast<float>(ray.direction.x);
  rh.ray.dir_y = static_cast<float>(ray.direction.y);
  rh.ray.dir_z = static_cast<float>(ray.direction.z);
  rh.ray.tnear = static_cast<float>(t_min);
  rh.ray.tfar = static_cast<float>(std::min(t_max, 3.0e38));
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(handles_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  const geom::TriangleMesh& m = meshes_[rh.hit.geomID];
  geom::Vec3 n{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
  if (!flat_normals_ && !m.normals.empty()) {
    const std::uint32_t* tri = &m.indices[3 * std::size_t{rh.hit.primID}];
    const double u = rh.hit.u, v = rh.hit.v;
    n = (1.0 - u - v) * geom::Vec3{m.normals[tri[0]]} + u * geom::Vec3{m.normals[tri[1]]} +
        v * geom::Vec3{m.normals[tri[2]]};
  }
  const double len = glm::length(n);
  return MeshHit{{rh.ray.tfar, len > 0 ? n / len : geom::Vec3{0, 0, 1}}, rh.hit.geomID, rh.hit.primID,
                 rh.hit.u, rh.hit.v};
}

std::optional<geom::Vec3> EmbreeMeshes::extrapolated_normal(unsigned mesh, unsigned triangle,
                                                            const geom::Ray& ray,
                                                            const geom::ExactNormals* exact, double* plane_t) const {
  const geom::TriangleMesh& m = meshes_[mesh];
  const std::uint32_t* tri = &m.indices[3 * std::size_t{triangle}];
  const geom::Vec3 a{m.positions[tri[0]]}, b{m.positions[tri[1]]}, c{m.positions[tri[2]]};
  const geom::Vec3 face = glm::cross(b - a, c - a);
  const double denom = glm::dot(face, ray.direction);
  if (std::abs(denom) < 1e-300) return std::nullopt;
  const double t = glm::dot(face, a - ray.origin) / denom;
  if (plane_t) *plane_t = t;
  if (!exact && (flat_normals_ || m.normals.empty())) return glm::normalize(face);
  const geom::Vec3 p = ray.at(t);
  // Barycentric coordinates of p in the plane (any sign).
  const double area = glm::dot(face, face);
  const double u = glm::dot(glm::cross(p - a, c - a), face) / area;  // weight of b
  const double v = glm::dot(glm::cross(b - a, p - a), face) / area;  // weight of c
  if (exact)
    if (auto n = exact->normal(mesh, triangle, u, v, &ray)) return n;
  if (m.normals.empty()) return glm::normalize(face);
  const geom::Vec3 n = (1.0 - u - v) * geom::Vec3{m.normals[tri[0]]} + u * geom::Vec3{m.normals[tri[1]]} +
                       v * geom::Vec3{m.normals[tri[2]]};
  const double len = glm::length(n);
  if (len == 0) return std::nullopt;
  return n / len;
}

}  // namespace cs::render
