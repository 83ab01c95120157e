#include "cs/geom/triangle_mesh.h"

#include "cs/geom/vertex_welder.h"

#include <array>
#include <cstring>

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace cs::geom {

Bounds TriangleMesh::bounds() const {
  Bounds b{Vec3{INFINITY}, Vec3{-INFINITY}};
  for (const glm::vec3& p : positions) {
    b.lo = glm::min(b.lo, Vec3{p});
    b.hi = glm::max(b.hi, Vec3{p});
  }
  return b;
}

std::string validate(const TriangleMesh& m) {
  if (m.indices.empty() || m.positions.empty()) return "mesh has no triangles";
  if (m.indices.size() % 3 != 0) return "mesh index count is not a multiple of 3";
  for (std::uint32_t i : m.indices)
    if (i >= m.positions.size()) return "mesh index " + std::to_string(i) + " is out of range";
  const auto finite = [](const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (const glm::vec3& p : m.positions)
    if (!finite(p)) return "mesh has a non-finite vertex position";
  if (!m.normals.empty() && m.normals.size() != m.positions.size())
    return "mesh has " + std::to_string(m.normals.size()) + " normals for " +
           std::to_string(m.positions.size()) + " vertices";
  for (const glm::vec3& n : m.normals)
    if (!finite(n)) return "mesh has a non-finite normal";
  return {};
}

void compute_vertex_normals(TriangleMesh& m) {
  m.normals.assign(m.positions.size(), glm::vec3{0});
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    // The cross product's length is twice the area: area weighting for free.
    const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    m.normals[a] += n;
    m.normals[b] += n;
    m.normals[c] += n;
  }
  for (glm::vec3& n : m.normals) {
    const float len = glm::length(n);
    n = len > 0 ? n / len : glm::vec3{0, 0, 1};
  }
}

TriangleMesh tessellate_sphere(const Vec3& centre, double radius, int stacks, int slices) {
  TriangleMesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = core::kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * core::kPi * j / slices;
      const Vec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      m.positions.emplace_back(centre + radius * n);
      m.normals.emplace_back(n);
    }
  }
  const auto vertex = [slices](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const auto a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (i != stacks - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  return m;
}

TriangleMesh tessellate_torus(double major, double minor, int rings, int sides) {
  TriangleMesh m;
  for (int i = 0; i < rings; ++i) {
    const double u = 2.0 * core::kPi * i / rings;
    for (int j = 0; j < sides; ++j) {
      const double v = 2.0 * core::kPi * j / sides;
      const Vec3 n{std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
      m.positions.emplace_back(Vec3{major * std::cos(u), major * std::sin(u), 0} + minor * n);
      m.normals.emplace_back(n);
    }
  }
  const auto vertex = [&](int i, int j) { return static_cast<std::uint32_t>((i % rings) * sides + j % sides); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      const auto a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  return m;
}

void weld_vertices(TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  const bool with_normals = mesh.normals.size() == n;
  std::size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::vector<std::uint32_t> table(capacity, kEmpty);
  std::vector<std::uint32_t> remap(n);
  const auto same = [&](std::size_t a, std::size_t b) {
    return vertex_bits(mesh.positions[a]) == vertex_bits(mesh.positions[b]) &&
           (!with_normals || vertex_bits(mesh.normals[a]) == vertex_bits(mesh.normals[b]));
  };
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t h = mix_vertex_bits(kVertexHashSeed, mesh.positions[i], kPositionHashMultiplier);
    if (with_normals) h = mix_vertex_bits(h, mesh.normals[i], kNormalHashMultiplier);
    std::size_t slot = static_cast<std::size_t>(h ^ (h >> 29)) & (capacity - 1);
    while (table[slot] != kEmpty && !same(table[slot], i)) slot = (slot + 1) & (capacity - 1);
    if (table[slot] == kEmpty) {
      // A new vertex: move it down to its final place (kept <= i, so nothing unread is overwritten).
      mesh.positions[kept] = mesh.positions[i];
      if (with_normals) mesh.normals[kept] = mesh.normals[i];
      table[slot] = static_cast<std::uint32_t>(kept);
      remap[i] = static_cast<std::uint32_t>(kept++);
    } else {
      remap[i] = table[slot];
    }
  }
  mesh.positions.resize(kept);
  mesh.positions.shrink_to_fit();
  if (with_normals) {
    mesh.normals.resize(kept);
    mesh.normals.shrink_to_fit();
  }
  for (std::uint32_t& index : mesh.indices)
    if (index < n) index = remap[index];
}

}  // namespace cs::geom
