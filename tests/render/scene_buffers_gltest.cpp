// What a mesh costs on the GPU (docs/benchmarks.md's figure for a 10M-triangle model): 12
// bytes a vertex for its position, 12 for its normal, 12 a triangle for its indices, and 24
// a vertex for the curvature tensors once an analysis asks for them; nothing kept besides.
#include <gtest/gtest.h>

#include <memory>

#include <cs/geom/scene.h>
#include <cs/geom/triangle_mesh.h>

#include "gl/gl_context.h"
#include "gl/scene_buffers.h"

namespace cs::render::gl {
namespace {

TEST(SceneBuffers, AMeshTakesItsPositionsNormalsIndicesAndOnceAskedItsTensors) {
  const std::unique_ptr<GlContext> context = create_headless_context();
  geom::Scene scene;
  scene.meshes.push_back(geom::tessellate_sphere({0, 0, 0}, 1.0, 20, 40));
  geom::TriangleMesh flat = geom::tessellate_sphere({3, 0, 0}, 1.0, 10, 10);
  flat.normals.clear();  // flat shading only: no normal buffer
  scene.meshes.push_back(flat);
  const auto vertices = [&](std::size_t i) { return static_cast<long long>(scene.meshes[i].positions.size()); };
  const auto triangles = [&](std::size_t i) { return static_cast<long long>(scene.meshes[i].triangle_count()); };
  SceneBuffers buffers(scene);
  const long long meshes = 24 * vertices(0) + 12 * triangles(0) + 12 * vertices(1) + 12 * triangles(1);
  EXPECT_EQ(buffers.mesh_bytes(), meshes);
  buffers.add_curvature(scene);
  EXPECT_EQ(buffers.mesh_bytes(), meshes + 24 * (vertices(0) + vertices(1)));
}

}  // namespace
}  // namespace cs::render::gl
