#include "cs/geom/smooth_normals.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace cs::geom {

namespace {

// The unit normal of corner c's face and the face's angle at that corner (both 0 for a
// degenerate face, which then weighs nothing).
std::pair<glm::dvec3, double> corner_normal_and_angle(const TriangleMesh& mesh, std::size_t c) {
  const std::size_t f = c / 3, k = c % 3;
  const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[mesh.indices[3 * f]]),
                           glm::dvec3(mesh.positions[mesh.indices[3 * f + 1]]),
                           glm::dvec3(mesh.positions[mesh.indices[3 * f + 2]])};
  const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  const double len = glm::length(n);
  if (!(len > 0)) return {glm::dvec3(0.0), 0.0};
  const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
  const double la = glm::length(a), lb = glm::length(b);
  const double angle = la > 0 && lb > 0 ? std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) : 0.0;
  return {n / len, angle};
}

}  // namespace

// Memory is what matters here: a 10M-triangle import peaks in this function. Beside the
// mesh it holds the corners around each vertex (4 bytes a corner and a vertex) and the
// normals; each face's normal is recomputed at its three corners instead of being stored.
void smooth_normals(TriangleMesh& mesh, double crease) {
  const std::size_t n = mesh.positions.size(), corner_count = mesh.indices.size();
  if (corner_count >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("more than 2^32 - 2 triangle corners");
  // Corners around each vertex, compressed: vertex v's are corners[start[v] .. start[v + 1]),
  // in increasing order.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::uint32_t v : mesh.indices) ++start[v];
  for (std::size_t v = 1; v < n; ++v) start[v] += start[v - 1];  // start[v]: the end of v's corners
  start[n] = static_cast<std::uint32_t>(corner_count);
  std::vector<std::uint32_t> corners(corner_count);
  for (std::size_t c = corner_count; c-- > 0;) corners[--start[mesh.indices[c]]] = static_cast<std::uint32_t>(c);

  const double cos_crease = std::cos(std::clamp(crease, 0.0, core::kPi));
  // A vertex keeps its index for its first normal; corners that need another one get a new
  // vertex after the existing ones (applied at the end, so faces keep their positions).
  mesh.normals.assign(n, glm::vec3(0, 0, 1));
  std::vector<std::pair<std::uint32_t, std::uint32_t>> moved;  // (corner, new vertex)
  std::vector<glm::vec3> split_positions, split_normals;
  std::vector<std::pair<glm::dvec3, double>> star;          // this vertex's corners' faces
  std::vector<std::pair<glm::vec3, std::uint32_t>> made;    // normals made for this vertex
  for (std::size_t v = 0; v < n; ++v) {
    star.clear();
    made.clear();
    for (std::size_t i = start[v]; i < start[v + 1]; ++i) star.push_back(corner_normal_and_angle(mesh, corners[i]));
    for (std::size_t i = 0; i < star.size(); ++i) {
      const glm::dvec3 own = star[i].first;
      glm::dvec3 sum{0.0};
      for (const auto& [normal, angle] : star)
        if (glm::dot(own, normal) >= cos_crease - 1e-12) sum += angle * normal;
      const double len = glm::length(sum);
      const glm::vec3 normal = len > 0 ? glm::vec3(sum / len) : glm::vec3(0, 0, 1);
      std::uint32_t index = 0;
      bool found = false;
      for (const auto& [m, k] : made)
        if (glm::dot(m - normal, m - normal) < 1e-12f) {
          index = k, found = true;
          break;
        }
      if (!found) {
        if (made.empty()) {
          index = static_cast<std::uint32_t>(v);
          mesh.normals[v] = normal;
        } else {
          if (n + split_positions.size() >= std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("more than 2^32 - 2 vertices after splitting at creases");
          index = static_cast<std::uint32_t>(n + split_positions.size());
          split_positions.push_back(mesh.positions[v]);
          split_normals.push_back(normal);
        }
        made.emplace_back(normal, index);
      }
      if (index != v) moved.emplace_back(corners[start[v] + i], index);
    }
  }
  corners = {};
  for (const auto& [c, index] : moved) mesh.indices[c] = index;

  // Vertices no corner uses (those of skipped degenerate faces) are dropped: renumber the rest.
  std::vector<std::uint32_t>& new_index = start;  // reused: start[v] < start[v + 1] iff v is used
  std::uint32_t kept = 0;
  for (std::size_t v = 0; v < n; ++v) {
    const bool used = start[v] < start[v + 1];
    new_index[v] = kept;  // start[v] is not read again after this
    if (used) {
      mesh.positions[kept] = mesh.positions[v];
      mesh.normals[kept] = mesh.normals[v];
      ++kept;
    }
  }
  if (kept != n) {
    for (std::uint32_t& i : mesh.indices)
      i = i < n ? new_index[i] : static_cast<std::uint32_t>(kept + (i - n));
  }
  mesh.positions.resize(kept);
  mesh.normals.resize(kept);
  mesh.positions.reserve(kept + split_positions.size());  // exactly: no doubling of a big array
  mesh.normals.reserve(kept + split_normals.size());
  mesh.positions.insert(mesh.positions.end(), split_positions.begin(), split_positions.end());
  mesh.normals.insert(mesh.normals.end(), split_normals.begin(), split_normals.end());
}

}  // namespace cs::geom
