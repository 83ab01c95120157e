#include "cs/geom/benchmark_scenes.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "cs/geom/builtin_scenes.h"
#include "cs/geom/iso_surface.h"

namespace cs::geom {

Scene quad_scene(double aspect) {
  Scene s;
  s.name = "quad";
  TriangleMesh m;
  const float w = static_cast<float>(aspect), h = 1.0f;
  m.positions = {{-w, -h, 0}, {w, -h, 0}, {w, h, 0}, {-w, h, 0}};
  // Corner normals tilted 20 degrees outwards: a smoothly varying normal field.
  const auto t = static_cast<float>(std::tan(core::radians(20.0)));
  for (const glm::vec3& p : m.positions) m.normals.push_back(glm::normalize(glm::vec3{p.x / w * t, p.y * t, 1.0f}));
  m.indices = {0, 1, 2, 0, 2, 3};
  s.meshes.push_back(std::move(m));
  s.camera.projection = Projection::Orthographic;
  s.camera.eye = {0, 0, 3};
  s.camera.view_height = 2.0;  // the quad fills the view exactly
  return s;
}

Scene body_scene(std::size_t triangles, bool shared_vertices) {
  // A UV ellipsoid with 2 * stacks * slices - 2 * slices triangles, slices = 2 stacks.
  const int stacks = static_cast<int>(std::ceil(0.5 + std::sqrt(0.25 + static_cast<double>(triangles) / 4.0)));
  const int slices = 2 * stacks;
  TriangleMesh sphere = tessellate_sphere(Vec3{0}, 1.0, stacks, slices);
  sphere.indices.resize(3 * std::min(triangles, sphere.triangle_count()));
  const glm::vec3 radii{2.2f, 0.9f, 0.7f};
  for (glm::vec3& p : sphere.positions) p *= radii;
  // Normals of the ellipsoid: gradient of the implicit function, normalized.
  for (std::size_t i = 0; i < sphere.positions.size(); ++i)
    sphere.normals[i] = glm::normalize(sphere.positions[i] / (radii * radii));
  Scene s;
  s.name = "body";
  if (shared_vertices) {
    s.meshes.push_back(std::move(sphere));
  } else {
    TriangleMesh m;
    m.positions.reserve(sphere.indices.size());
    m.normals.reserve(sphere.indices.size());
    for (std::uint32_t i : sphere.indices) {
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.push_back(sphere.positions[i]);
      m.normals.push_back(sphere.normals[i]);
    }
    s.meshes.push_back(std::move(m));
  }
  s.camera.eye = {3.6, 4.2, 2.6};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y = core::radians(35);
  return s;
}

Scene volume_bench_scene(int n, bool dvr) {
  SceneOptions o;
  o.volume_samples = n;
  Scene s = *builtin_scene("marschner-lobb", o);  // the isosurface, framed
  s.name = dvr ? "dvr" : "iso";
  if (!dvr) return s;
  const auto& iso = dynamic_cast<const IsoSurface&>(*s.surfaces.front());
  VolumeObject v;
  v.volume = iso.shared_volume();
  const auto [lo, hi] = v.volume->range();
  v.transfer = std::make_shared<TransferFunction>(*TransferFunction::preset("hot", lo, hi));
  s.volumes.push_back(v);
  s.surfaces.clear();
  return s;
}

}  // namespace cs::geom
