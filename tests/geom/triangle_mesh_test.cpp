#include <cs/geom/triangle_mesh.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {
namespace {

TEST(TriangleMesh, TessellatedSphereIsValidClosedAndOutwardFacing) {
  const TriangleMesh m = tessellate_sphere(Vec3{0}, 1.0, 32, 64);
  EXPECT_EQ(validate(m), "");
  EXPECT_EQ(m.triangle_count(), static_cast<std::size_t>(2 * 32 * 64 - 2 * 64));
  double volume = 0;  // divergence theorem: positive for outward-facing triangles
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  EXPECT_NEAR(volume, 4.0 / 3.0 * M_PI, 0.02);
}

TEST(TriangleMesh, ComputedNormalsApproximateTheSphere) {
  TriangleMesh m = tessellate_sphere(Vec3{0}, 1.0, 32, 64);
  m.normals.clear();
  compute_vertex_normals(m);
  for (std::uint32_t i : m.indices)  // vertices that no triangle uses get no normal
    EXPECT_GT(glm::dot(m.normals[i], glm::normalize(m.positions[i])), 0.99f) << i;
}

TEST(TriangleMesh, ValidateNamesTheProblem) {
  TriangleMesh m;
  EXPECT_NE(validate(m).find("no triangles"), std::string::npos);
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 3};
  EXPECT_NE(validate(m).find("out of range"), std::string::npos);
  m.indices = {0, 1, 2};
  m.positions[1].x = NAN;
  EXPECT_NE(validate(m).find("non-finite"), std::string::npos);
  m.positions[1].x = 1;
  m.normals = {{0, 0, 1}};
  EXPECT_NE(validate(m).find("normals"), std::string::npos);
}

}  // namespace
}  // namespace cs::geom

namespace cs::geom {
namespace {

TEST(WeldVertices, MergesIdenticalCornersAndKeepsDifferentNormalsApart) {
  // Two triangles of a unit square, every corner stored separately (as in an STL).
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2, 3, 4, 5};
  TriangleMesh without = m;
  weld_vertices(without);
  ASSERT_EQ(without.positions.size(), 4u);
  EXPECT_EQ(without.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(without.positions[3], glm::vec3(0, 1, 0));
  // With normals, corners meet only where the normals agree too.
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 0, 1}};
  weld_vertices(m);
  EXPECT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.indices[3], 0u);
  EXPECT_NE(m.indices[4], m.indices[2]);
  EXPECT_EQ(validate(m), "");
}

TEST(WeldVertices, ManyVerticesWeldLikeAGrid) {
  // An n x n grid stored as separate triangles: (n+1)^2 distinct corners remain.
  const int n = 200;
  TriangleMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (auto [di, dj] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}) {
        m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
        m.positions.emplace_back(0.1f * static_cast<float>(i + di), 0.1f * static_cast<float>(j + dj), 0.0f);
      }
  weld_vertices(m);
  EXPECT_EQ(m.positions.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
  EXPECT_EQ(validate(m), "");
}

}  // namespace
}  // namespace cs::geom

#include <cs/geom/polyline_tangents.h>

namespace cs::geom {
namespace {

TEST(PolylineTangents, CentralInsideOneSidedAtTheEndsZeroWhereDegenerate) {
  const auto t = polyline_tangents({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}});
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(glm::length(t[0] - Vec3{1, 0, 0}), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(t[1] - glm::normalize(Vec3{1, 1, 0})), 0.0, 1e-12);  // (p2 - p0)
  EXPECT_NEAR(glm::length(t[2] - Vec3{0, 1, 0}), 0.0, 1e-12);                   // (p3 - p1)
  EXPECT_EQ(t[3], Vec3{0});                                                       // p3 == p2
  EXPECT_TRUE(polyline_tangents({}).empty());
}

}  // namespace
}  // namespace cs::geom
