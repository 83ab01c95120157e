#include "cs/geom/smooth_normals.h"

#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace cs::geom {

void smooth_normals(TriangleMesh& mesh, double crease) {
  const std::size_t faces = mesh.triangle_count();
  std::vector<glm::dvec3> face_normal(faces);
  std::vector<double> corner_angle(3 * faces, 0.0);
  // Corners around each vertex (compressed: offsets, then corner ids).
  std::vector<std::size_t> start(mesh.positions.size() + 1, 0);
  for (std::uint32_t v : mesh.indices) ++start[v + 1];
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) start[v + 1] += start[v];
  std::vector<std::size_t> corners(mesh.indices.size()), fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) corners[fill[mesh.indices[c]]++] = c;

  for (std::size_t f = 0; f < faces; ++f) {
    const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[mesh.indices[3 * f]]),
                             glm::dvec3(mesh.positions[mesh.indices[3 * f + 1]]),
                             glm::dvec3(mesh.positions[mesh.indices[3 * f + 2]])};
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(n);
    if (!(len > 0)) continue;  // degenerate: no normal, no weight
    face_normal[f] = n / len;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double la = glm::length(a), lb = glm::length(b);
      if (la > 0 && lb > 0) corner_angle[3 * f + k] = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
    }
  }

  const double cos_crease = std::cos(std::clamp(crease, 0.0, core::kPi));
  TriangleMesh out;
  out.indices.resize(mesh.indices.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    std::vector<std::pair<glm::vec3, std::uint32_t>> made;  // normals made for this vertex
    for (std::size_t i = start[v]; i < start[v + 1]; ++i) {
      const std::size_t c = corners[i];
      const glm::dvec3 own = face_normal[c / 3];
      glm::dvec3 sum{0.0};
      for (std::size_t j = start[v]; j < start[v + 1]; ++j) {
        const std::size_t d = corners[j];
        if (glm::dot(own, face_normal[d / 3]) >= cos_crease - 1e-12) sum += corner_angle[d] * face_normal[d / 3];
      }
      const double len = glm::length(sum);
      const glm::vec3 n = len > 0 ? glm::vec3(sum / len) : glm::vec3(0, 0, 1);
      std::uint32_t index = 0;
      bool found = false;
      for (const auto& [m, k] : made)
        if (glm::dot(m - n, m - n) < 1e-12f) {
          index = k, found = true;
          break;
        }
      if (!found) {
        index = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(n);
        made.emplace_back(n, index);
      }
      out.indices[c] = index;
    }
  }
  mesh = std::move(out);
}

}  // namespace cs::geom
