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
  return mesh_hit(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z},
                  rh.ray.tfar);
}

EmbreeMeshes::MeshHit EmbreeMeshes::mesh_hit(unsigned mesh, unsigned triangle, float u, float v,
                                             const geom::Vec3& face_normal, float t) const {
  const geom::TriangleMesh& m = meshes_[mesh];
  geom::Vec3 n = face_normal;
  if (!flat_normals_ && !m.normals.empty()) {
    const std::uint32_t* tri = &m.indices[3 * std::size_t{triangle}];
    const double du = u, dv = v;
    n = (1.0 - du - dv) * geom::Vec3{m.normals[tri[0]]} + du * geom::Vec3{m.normals[tri[1]]} +
        dv * geom::Vec3{m.normals[tri[2]]};
  }
  const double len = glm::length(n);
  return MeshHit{{t, len > 0 ? n / len : geom::Vec3{0, 0, 1}}, mesh, triangle, u, v};
}

void EmbreeMeshes::intersect_packet(const geom::Ray* rays, const double* t_max, int count,
                                    std::optional<MeshHit>* out) const {
  for (int i = 0; i < count; ++i) out[i].reset();
  if (meshes_.empty() || count <= 0) return;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // a tile of primary rays
  alignas(64) int valid[kPacket];
  alignas(64) RTCRayHit16 rh{};
  for (int i = 0; i < kPacket; ++i) {
    valid[i] = i < count ? -1 : 0;
    if (i >= count) continue;
    const geom::Ray& r = rays[i];
    rh.ray.org_x[i] = static_cast<float>(r.origin.x);
    rh.ray.org_y[i] = static_cast<float>(r.origin.y);
    rh.ray.org_z[i] = static_cast<float>(r.origin.z);
    rh.ray.dir_x[i] = static_cast<float>(r.direction.x);
    rh.ray.dir_y[i] = static_cast<float>(r.direction.y);
    rh.ray.dir_z[i] = static_cast<float>(r.direction.z);
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = static_cast<float>(std::min(t_max[i], 3.0e38));
    rh.ray.mask[i] = 0xFFFFFFFFu;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, handles_->scene, &context, &rh);
  for (int i = 0; i < count; ++i)
    if (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID)
      out[i] = mesh_hit(rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i], rh.hit.v[i],
                        {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]}, rh.ray.tfar[i]);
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
