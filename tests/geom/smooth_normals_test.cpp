#include <cs/geom/smooth_normals.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::geom {
namespace {

// A unit cube centred at the origin, each quad split along the diagonal `flip` chooses.
TriangleMesh cube(bool flip) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads)
    if (flip) m.indices.insert(m.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    else m.indices.insert(m.indices.end(), {q[1], q[2], q[3], q[1], q[3], q[0]});
  return m;
}

TEST(SmoothNormals, CreaseKeepsCubeEdgesSharp) {
  TriangleMesh m = cube(false);
  smooth_normals(m, core::radians(40));
  EXPECT_EQ(validate(m), "");
  EXPECT_EQ(m.positions.size(), 24u);  // every corner of every face its own vertex
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(m.normals[m.indices[t + k]], face), 1.0f, 1e-6f);
  }
}

TEST(SmoothNormals, AngleWeightingDoesNotDependOnTriangulation) {
  for (bool flip : {false, true}) {
    TriangleMesh m = cube(flip);
    smooth_normals(m, core::radians(180));
    EXPECT_EQ(m.positions.size(), 8u);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      // Each face meets a corner at 90 degrees in all, however it was split: the normal is
      // the corner's diagonal.
      const glm::vec3 expected = glm::normalize(m.positions[i]);
      EXPECT_NEAR(glm::dot(m.normals[i], expected), 1.0f, 1e-6f) << i << (flip ? " flipped" : "");
    }
  }
}

TEST(SmoothNormals, DegenerateFacesDoNotPoisonTheirNeighbours) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  m.indices = {0, 1, 2, 0, 1, 3};  // the second triangle has no area
  smooth_normals(m, core::radians(40));
  for (const glm::vec3& n : m.normals) {
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  }
  EXPECT_NEAR(m.normals[m.indices[0]].z, 1.0f, 1e-6f);
}

TEST(SmoothNormals, TrianglesKeepTheirCornersAndUnusedVerticesGo) {
  // The cube with three vertices no triangle uses, one before, one among and one after its
  // corners: the vertices split at the creases and the renumbering must not move a corner.
  TriangleMesh m = cube(false);
  m.positions.insert(m.positions.begin(), glm::vec3(9, 9, 9));
  for (std::uint32_t& i : m.indices) i += i >= 4 ? 2 : 1;
  m.positions.insert(m.positions.begin() + 5, glm::vec3(8, 8, 8));
  m.positions.emplace_back(7, 7, 7);
  const TriangleMesh before = m;
  smooth_normals(m, core::radians(40));
  EXPECT_EQ(validate(m), "");
  EXPECT_EQ(m.positions.size(), 24u);
  ASSERT_EQ(m.indices.size(), before.indices.size());
  for (std::size_t c = 0; c < m.indices.size(); ++c)
    EXPECT_EQ(m.positions[m.indices[c]], before.positions[before.indices[c]]) << "corner " << c;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {  // and each corner its face's normal (40-degree crease)
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::dot(m.normals[m.indices[t + k]], face), 1.0f, 1e-6f) << t;
  }
  for (const glm::vec3& p : m.positions) EXPECT_LT(p.x, 1.0f);  // the unused ones are gone
}

}  // namespace
}  // namespace cs::geom
