#include "cs/geom/mesh_curvature.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cs::geom {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Fitting = CGAL::Monge_via_jet_fitting<Kernel>;

// Each vertex's neighbours across an edge (compressed rows).
struct Adjacency {
  std::vector<std::uint32_t> start, neighbours;
};

Adjacency adjacency(const TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<std::uint32_t> count(n + 1, 0);
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) count[mesh.indices[i] + 1] += 2;
  Adjacency a;
  a.start.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) a.start[v + 1] = a.start[v] + count[v + 1];
  a.neighbours.resize(a.start[n]);
  std::vector<std::uint32_t> fill(a.start.begin(), a.start.end() - 1);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[t + k];
      a.neighbours[fill[v]++] = mesh.indices[t + (k + 1) % 3];
      a.neighbours[fill[v]++] = mesh.indices[t + (k + 2) % 3];
    }
  // Each edge appears twice per triangle pair: keep each neighbour once.
  for (std::size_t v = 0; v < n; ++v) {
    auto first = a.neighbours.begin() + a.start[v], last = a.neighbours.begin() + a.start[v + 1];
    std::sort(first, last);
    const auto end = std::unique(first, last);
    std::fill(end, last, std::numeric_limits<std::uint32_t>::max());
  }
  return a;
}

std::vector<glm::dvec3> face_normals_at_vertices(const TriangleMesh& mesh) {
  std::vector<glm::dvec3> n(mesh.positions.size(), glm::dvec3{0});
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                     c = mesh.positions[mesh.indices[t + 2]];
    const glm::dvec3 area = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) n[mesh.indices[t + k]] += area;
  }
  return n;
}

// Vertex v first, then its rings until there are enough points (at most the 3-ring).
void gather_rings(const Adjacency& a, std::uint32_t v, std::vector<std::uint32_t>& out) {
  out.assign(1, v);
  std::size_t ring_begin = 0;
  for (int ring = 0; ring < 3 && (ring < 2 || out.size() < static_cast<std::size_t>(kMinimumFitPoints)); ++ring) {
    const std::size_t ring_end = out.size();
    for (std::size_t i = ring_begin; i < ring_end; ++i)
      for (std::uint32_t j = a.start[out[i]]; j < a.start[out[i] + 1]; ++j) {
        const std::uint32_t w = a.neighbours[j];
        if (w == std::numeric_limits<std::uint32_t>::max()) break;
        if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
      }
    ring_begin = ring_end;
  }
}

}  // namespace

std::vector<core::CurvatureTensor> estimate_vertex_curvature(const TriangleMesh& mesh,
                                                             const std::function<void(double)>& progress) {
  const std::size_t n = mesh.positions.size();
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<core::CurvatureTensor> out(n, core::CurvatureTensor{nan, nan, nan, nan, nan, nan});
  if (n == 0) return out;
  const Adjacency a = adjacency(mesh);
  const std::vector<glm::dvec3> face_normals = mesh.normals.size() == n ? std::vector<glm::dvec3>{} : face_normals_at_vertices(mesh);
  constexpr std::size_t kPoints = (kJetFitDegree + 1) * (kJetFitDegree + 2) / 2;
  std::atomic<std::size_t> done{0};
  std::mutex report;
  std::exception_ptr stopped;
  std::atomic<bool> stopping{false};
  constexpr std::size_t kChunk = 4096;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk), [&](const tbb::blocked_range<std::size_t>& range) {
    if (stopping) return;
    std::vector<std::uint32_t> ring;
    std::vector<Kernel::Point_3> points;
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      gather_rings(a, static_cast<std::uint32_t>(v), ring);
      if (ring.size() < std::max<std::size_t>(kPoints, kMinimumFitPoints / 2)) continue;
      points.clear();
      for (std::uint32_t w : ring) points.emplace_back(mesh.positions[w].x, mesh.positions[w].y, mesh.positions[w].z);
      const glm::dvec3 normal = face_normals.empty() ? glm::dvec3(mesh.normals[v]) : face_normals[v];
      if (!(glm::length(normal) > 0)) continue;
      try {
        Fitting fitting;
        Fitting::Monge_form form = fitting(points.begin(), points.end(), kJetFitDegree, 2);
        form.comply_wrt_given_normal(Kernel::Vector_3(normal.x, normal.y, normal.z));
        // CGAL's curvatures are positive where the surface bends towards the normal; ours
        // where it bends away, so ours are its negated, in the other order.
        const auto max_dir = form.maximal_principal_direction(), min_dir = form.minimal_principal_direction();
        core::Curvature c;
        c.k1 = -form.principal_curvatures(1);
        c.k2 = -form.principal_curvatures(0);
        c.d1 = {min_dir.x(), min_dir.y(), min_dir.z()};
        c.d2 = {max_dir.x(), max_dir.y(), max_dir.z()};
        if (std::isfinite(c.k1) && std::isfinite(c.k2)) out[v] = core::tensor_of(c);
      } catch (const std::exception&) {
        // CGAL's preconditions (a degenerate neighbourhood): no estimate at this vertex.
      }
    }
    done += range.size();
    if (progress) {
      std::lock_guard lock(report);
      if (stopped) return;
      try {
        // Read under the lock: reports never run backwards.
        progress(static_cast<double>(done.load()) / static_cast<double>(n));
      } catch (...) {
        stopped = std::current_exception();
        stopping = true;
      }
    }
  });
  if (stopped) std::rethrow_exception(stopped);
  return out;
}

std::vector<core::CurvatureTensor> exact_vertex_curvature(const TriangleMesh& mesh, unsigned mesh_index,
                                                          const ExactNormals& exact) {
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<core::CurvatureTensor> out(mesh.positions.size(), core::CurvatureTensor{nan, nan, nan, nan, nan, nan});
  std::vector<char> done(mesh.positions.size(), 0);
  // Each vertex at its first triangle's corner: barycentric (0, 0), (1, 0) or (0, 1). Where
  // the surface has none there (a pole, an apex), a point 1% of the way into the triangle
  // stands in, so that the triangles around it are not left without a value.
  constexpr double corner_uv[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  constexpr double inside_uv[3][2] = {{0.01, 0.01}, {0.98, 0.01}, {0.01, 0.98}};
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[t + k];
      if (done[v]) continue;
      const auto triangle = static_cast<unsigned>(t / 3);
      auto c = exact.curvature(mesh_index, triangle, corner_uv[k][0], corner_uv[k][1], nullptr);
      if (!c) c = exact.curvature(mesh_index, triangle, inside_uv[k][0], inside_uv[k][1], nullptr);
      if (!c) continue;  // another triangle of this vertex may have one
      out[v] = core::tensor_of(*c);
      done[v] = 1;
    }
  return out;
}

}  // namespace cs::geom
