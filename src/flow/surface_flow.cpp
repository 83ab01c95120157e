#include "cs/flow/surface_flow.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cs::flow {
namespace {

struct Corners {
  Vec3 a, b, c;
};

Corners corners(const geom::TriangleMesh& m, std::uint32_t t) {
  return {Vec3(m.positions[m.indices[3 * t]]), Vec3(m.positions[m.indices[3 * t + 1]]),
          Vec3(m.positions[m.indices[3 * t + 2]])};
}

// Barycentric coordinates of q's projection onto the triangle's plane (any sign).
Vec3 barycentric(const Corners& k, const Vec3& q) {
  const Vec3 e0 = k.b - k.a, e1 = k.c - k.a, d = q - k.a;
  const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const double d20 = glm::dot(d, e0), d21 = glm::dot(d, e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 0)) return Vec3{1, 0, 0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1 - v - w, v, w};
}

// The point of triangle k nearest q (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 nearest_on_triangle(const Corners& k, const Vec3& p) {
  const Vec3 ab = k.b - k.a, ac = k.c - k.a, ap = p - k.a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return k.a;
  const Vec3 bp = p - k.b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return k.b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return k.a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - k.c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return k.c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return k.a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return k.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (k.c - k.b);
  const double den = 1 / (va + vb + vc);
  return k.a + ab * (vb * den) + ac * (vc * den);
}

}  // namespace

SurfaceField::SurfaceField(std::shared_ptr<const geom::TriangleMesh> mesh, std::vector<Vec3> vectors)
    : mesh_(std::move(mesh)), vectors_(std::move(vectors)) {
  if (!mesh_ || mesh_->triangle_count() == 0) throw std::invalid_argument("a surface field needs a mesh with triangles");
  if (vectors_.size() != mesh_->positions.size())
    throw std::invalid_argument("a surface field needs one vector per vertex (" + std::to_string(mesh_->positions.size()) +
                                "), got " + std::to_string(vectors_.size()));
  for (std::size_t i = 0; i < vectors_.size(); ++i)
    if (!std::isfinite(vectors_[i].x) || !std::isfinite(vectors_[i].y) || !std::isfinite(vectors_[i].z))
      throw std::invalid_argument("the surface field is not finite at vertex " + std::to_string(i));
  build();
}

SurfaceField SurfaceField::sampled(std::shared_ptr<const geom::TriangleMesh> mesh, const VectorField& field, double t,
                                   double offset) {
  if (!mesh || mesh->triangle_count() == 0) throw std::invalid_argument("a surface field needs a mesh with triangles");
  geom::TriangleMesh with_normals;
  const geom::TriangleMesh* m = mesh.get();
  if (m->normals.size() != m->positions.size()) {
    with_normals = *m;
    geom::compute_vertex_normals(with_normals);
    m = &with_normals;
  }
  const geom::Bounds b = m->bounds();
  const double step = offset > 0 ? offset : 0.005 * glm::length(b.hi - b.lo);
  std::vector<Vec3> v(m->positions.size(), Vec3{0});
  tbb::parallel_for(std::size_t{0}, v.size(), [&](std::size_t i) {
    const Vec3 p(m->positions[i]), n(m->normals[i]);
    for (int k = 0; k <= 4; ++k)
      for (const double side : {1.0, -1.0}) {
        if (const auto u = field.at(p + side * k * step * n, t)) {
          v[i] = *u;
          return;
        }
        if (k == 0) break;
      }
  });
  return SurfaceField(std::move(mesh), std::move(v));
}

void SurfaceField::build() {
  const geom::TriangleMesh& m = *mesh_;
  const std::size_t n = m.triangle_count();
  normals_.resize(n);
  neighbours_.assign(3 * n, -1);
  std::unordered_map<std::uint64_t, std::uint32_t> first;  // edge -> the first triangle * 4 + edge
  first.reserve(3 * n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const Corners k = corners(m, t);
    const Vec3 c = glm::cross(k.b - k.a, k.c - k.a);
    normals_[t] = glm::length(c) > 0 ? glm::normalize(c) : Vec3{0};
    for (int e = 0; e < 3; ++e) {  // edge e: opposite corner e
      std::uint64_t i = m.indices[3 * t + (e + 1) % 3], j = m.indices[3 * t + (e + 2) % 3];
      if (i > j) std::swap(i, j);
      const std::uint64_t key = (i << 32) | j;
      const auto [it, inserted] = first.try_emplace(key, t * 4 + static_cast<std::uint32_t>(e));
      if (inserted) continue;
      const std::uint32_t other = it->second / 4, oe = it->second % 4;
      // The first pair across an edge are neighbours (a non-manifold third is not joined).
      if (neighbours_[3 * other + oe] < 0 && neighbours_[3 * t + e] < 0) {
        neighbours_[3 * other + oe] = t;
        neighbours_[3 * t + e] = other;
      }
    }
  }
  grid_box_ = m.bounds();
  diagonal_ = glm::length(grid_box_.hi - grid_box_.lo);
  // Cells about the size of a few triangles (from the mean triangle area, so flat and thin
  // meshes get no more cells than volumes), at most 8 per triangle.
  const Vec3 size = glm::max(grid_box_.hi - grid_box_.lo, Vec3(1e-9 * (diagonal_ + 1e-30)));
  double area = 0;
  for (std::uint32_t t = 0; t < n; ++t) {
    const Corners k = corners(m, t);
    area += 0.5 * glm::length(glm::cross(k.b - k.a, k.c - k.a));
  }
  double cell = std::max(2 * std::sqrt(area / static_cast<double>(n)), 1e-6 * diagonal_ + 1e-30);
  for (;;) {
    grid_dims_ = glm::clamp(glm::ivec3(glm::ceil(size / cell)), glm::ivec3(1), glm::ivec3(1024));
    if (static_cast<double>(grid_dims_.x) * grid_dims_.y * grid_dims_.z <= 8.0 * static_cast<double>(n) + 64) break;
    cell *= 1.5;
  }
  grid_.assign(static_cast<std::size_t>(grid_dims_.x) * grid_dims_.y * grid_dims_.z, {});
  const Vec3 scale = Vec3(grid_dims_) / size;
  for (std::uint32_t t = 0; t < n; ++t) {
    const Corners k = corners(m, t);
    const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::floor((glm::min(k.a, glm::min(k.b, k.c)) - grid_box_.lo) * scale)),
                                     glm::ivec3(0), grid_dims_ - 1);
    const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((glm::max(k.a, glm::max(k.b, k.c)) - grid_box_.lo) * scale)),
                                     glm::ivec3(0), grid_dims_ - 1);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x)
          grid_[(static_cast<std::size_t>(z) * grid_dims_.y + y) * grid_dims_.x + x].push_back(t);
  }
}

std::optional<MeshPoint> SurfaceField::locate(const Vec3& p) const {
  const Vec3 size = glm::max(grid_box_.hi - grid_box_.lo, Vec3(1e-9 * (diagonal_ + 1e-30)));
  const Vec3 scale = Vec3(grid_dims_) / size;
  const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor((p - grid_box_.lo) * scale)), glm::ivec3(0), grid_dims_ - 1);
  double best = INFINITY;
  std::optional<MeshPoint> out;
  // Rings of cells outwards until the nearest found lies closer than the ring's inner side.
  const int max_ring = std::max(grid_dims_.x, std::max(grid_dims_.y, grid_dims_.z));
  const double cell = std::min(size.x / grid_dims_.x, std::min(size.y / grid_dims_.y, size.z / grid_dims_.z));
  for (int r = 0; r <= max_ring; ++r) {
    for (int z = c.z - r; z <= c.z + r; ++z)
      for (int y = c.y - r; y <= c.y + r; ++y)
        for (int x = c.x - r; x <= c.x + r; ++x) {
          if (std::max(std::abs(x - c.x), std::max(std::abs(y - c.y), std::abs(z - c.z))) != r) continue;
          if (x < 0 || y < 0 || z < 0 || x >= grid_dims_.x || y >= grid_dims_.y || z >= grid_dims_.z) continue;
          for (std::uint32_t t : grid_[(static_cast<std::size_t>(z) * grid_dims_.y + y) * grid_dims_.x + x]) {
            const Corners k = corners(*mesh_, t);
            const Vec3 q = nearest_on_triangle(k, p);
            const double d = glm::length(q - p);
            if (d < best) {
              best = d;
              out = MeshPoint{t, barycentric(k, q)};
            }
          }
        }
    if (out && best <= r * cell) break;
  }
  return out;
}

Vec3 SurfaceField::position(const MeshPoint& m) const {
  const Corners k = corners(*mesh_, m.triangle);
  return m.bary.x * k.a + m.bary.y * k.b + m.bary.z * k.c;
}

Vec3 SurfaceField::at(const MeshPoint& m) const {
  const std::uint32_t* i = &mesh_->indices[3 * m.triangle];
  const Vec3 v = m.bary.x * vectors_[i[0]] + m.bary.y * vectors_[i[1]] + m.bary.z * vectors_[i[2]];
  const Vec3 n = normals_[m.triangle];
  return v - glm::dot(v, n) * n;
}

namespace {

// One direction of a line: fixed steps of length h along the midpoint direction, walking
// across edges into the neighbouring triangles.
struct Walker {
  const SurfaceField& f;
  double sign;

  // Moves m by `length` along unit direction d in m's plane, across edges. False at the
  // mesh's boundary (m is left on it).
  bool walk(MeshPoint& m, Vec3 d, double length) const {
    for (int crossings = 0; crossings < 1000 && length > 0; ++crossings) {
      const Corners k = corners(f.mesh(), m.triangle);
      const Vec3 p = f.position(m);
      const Vec3 ahead = barycentric(k, p + d) - barycentric(k, p);  // change of bary per unit length
      double s = length;
      int exit = -1;
      for (int e = 0; e < 3; ++e)
        if (ahead[e] < 0) {
          const double se = std::max(0.0, m.bary[e]) / -ahead[e];
          if (se < s) s = se, exit = e;
        }
      m.bary = m.bary + s * ahead;
      length -= s;
      if (exit < 0) return true;
      m.bary[exit] = 0;
      const std::int64_t next = f.neighbour(m.triangle, exit);
      if (next < 0) return false;
      // The same point in the neighbour's coordinates; the direction turned into its plane.
      const Vec3 q = f.position(m);
      m.triangle = static_cast<std::uint32_t>(next);
      const Corners kn = corners(f.mesh(), m.triangle);
      m.bary = glm::clamp(barycentric(kn, q), Vec3(0), Vec3(1));
      m.bary /= m.bary.x + m.bary.y + m.bary.z;
      const Vec3 n = f.normal(m.triangle);
      const Vec3 turned = d - glm::dot(d, n) * n;
      if (!(glm::length(turned) > 1e-12)) return true;  // the surface folds back: stop here
      d = glm::normalize(turned);
    }
    return true;
  }

  // The unit direction of the field at m, or nullopt below the stagnation speed.
  std::optional<Vec3> direction(const MeshPoint& m, double stagnation) const {
    const Vec3 v = sign * f.at(m);
    const double l = glm::length(v);
    if (!(l > stagnation)) return std::nullopt;
    return v / l;
  }
};

void trace_one_way(const SurfaceField& f, MeshPoint m, double sign, const SurfaceTraceOptions& o, double h,
                   double max_length, std::vector<Vec3>& points, std::vector<Vec3>& velocities, Termination& end,
                   int& steps) {
  const Walker w{f, sign};
  double length = 0;
  for (int i = 0;; ++i) {
    if (i >= o.max_steps) {
      end = Termination::MaxSteps;
      return;
    }
    const auto d0 = w.direction(m, o.stagnation_speed);
    if (!d0) {
      end = Termination::Stagnation;
      return;
    }
    const double step = std::min(h, max_length - length);
    // Midpoint rule: half a step, the direction there, the whole step from the start.
    MeshPoint mid = m;
    Vec3 d = *d0;
    if (w.walk(mid, *d0, 0.5 * step)) {
      if (const auto dm = w.direction(mid, o.stagnation_speed)) {
        // Into the start triangle's plane.
        const Vec3 n = f.normal(m.triangle);
        const Vec3 t = *dm - glm::dot(*dm, n) * n;
        if (glm::length(t) > 1e-12) d = glm::normalize(t);
      }
    }
    const bool inside = w.walk(m, d, step);
    points.push_back(f.position(m));
    velocities.push_back(f.at(m));
    // A sink (a pole of a projected field, a vertex the field points into): the line goes
    // back and forth. Over the last kWindow steps it got less than a tenth of the way.
    constexpr std::size_t kWindow = 20;
    if (points.size() > kWindow &&
        glm::length(points.back() - points[points.size() - 1 - kWindow]) < 0.1 * static_cast<double>(kWindow) * h) {
      end = Termination::Stagnation;
      return;
    }
    ++steps;
    length += step;
    if (!inside) {
      end = Termination::DomainExit;
      return;
    }
    if (length >= max_length) {
      end = Termination::MaxLength;
      return;
    }
  }
}

}  // namespace

FieldLine trace_on_surface(const SurfaceField& f, const Vec3& seed, const SurfaceTraceOptions& o) {
  const double h = o.step > 0 ? o.step : f.diagonal() / 500;
  const double max_length = o.max_length > 0 ? o.max_length : 2 * f.diagonal();
  FieldLine line;
  line.direction = o.direction;
  const auto start = f.locate(seed);
  if (!start) return line;
  std::vector<Vec3> forward, backward;
  std::vector<Vec3> forward_velocity, backward_velocity;  // the surface field's, as walked
  if (o.direction != Direction::Backward)
    trace_one_way(f, *start, 1, o, h, max_length, forward, forward_velocity, line.forward_end, line.steps);
  if (o.direction != Direction::Forward)
    trace_one_way(f, *start, -1, o, h, max_length, backward, backward_velocity, line.backward_end, line.steps);
  line.points.assign(backward.rbegin(), backward.rend());
  line.velocities.assign(backward_velocity.rbegin(), backward_velocity.rend());
  line.seed_index = line.points.size();
  line.points.push_back(f.position(*start));
  line.velocities.push_back(f.at(*start));
  line.points.insert(line.points.end(), forward.begin(), forward.end());
  line.velocities.insert(line.velocities.end(), forward_velocity.begin(), forward_velocity.end());
  for (const Vec3& v : line.velocities) line.speeds.push_back(glm::length(v));
  // "time": the arc length from the seed, signed (a surface field here is steady).
  line.times.resize(line.points.size());
  for (std::size_t i = 0; i < line.points.size(); ++i)
    line.times[i] = (static_cast<double>(i) - static_cast<double>(line.seed_index)) * h;
  return line;
}

std::vector<FieldLine> trace_all_on_surface(const SurfaceField& f, const std::vector<Vec3>& seeds,
                                            const SurfaceTraceOptions& o) {
  std::vector<FieldLine> lines(seeds.size());
  ProgressCounter progress(seeds.size(), o.progress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      lines[i] = trace_on_surface(f, seeds[i], o);
      progress.add(1);
    }
  });
  return lines;
}

std::vector<Vec3> random_on_surface(const geom::TriangleMesh& m, int n, std::uint64_t seed) {
  std::vector<double> area(m.triangle_count());
  double total = 0;
  for (std::uint32_t t = 0; t < area.size(); ++t) {
    const Corners k = corners(m, t);
    total += 0.5 * glm::length(glm::cross(k.b - k.a, k.c - k.a));
    area[t] = total;
  }
  std::vector<Vec3> out;
  if (!(total > 0)) return out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    const double pick = u(rng) * total;
    const auto t = static_cast<std::uint32_t>(std::min<std::size_t>(
        static_cast<std::size_t>(std::lower_bound(area.begin(), area.end(), pick) - area.begin()), area.size() - 1));
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;  // uniform in the triangle
    const Corners k = corners(m, t);
    out.push_back(k.a + a * (k.b - k.a) + b * (k.c - k.a));
  }
  return out;
}

std::vector<FieldLine> evenly_spaced_on_surface(const SurfaceField& f, const SurfaceTraceOptions& options,
                                                const EvenSpacing& spacing) {
  const double separation = spacing.separation > 0 ? spacing.separation : f.diagonal() / 40;
  SurfaceTraceOptions o = options;
  o.step = o.step > 0 ? std::min(o.step, 0.25 * separation) : std::min(f.diagonal() / 500, 0.25 * separation);
  EvenSpace space;
  space.place = [&](const Vec3& p) -> std::optional<Vec3> {
    const auto m = f.locate(p);
    if (!m || !(glm::length(f.at(*m)) > o.stagnation_speed)) return std::nullopt;
    return f.position(*m);
  };
  space.trace = [&](const Vec3& p) { return trace_on_surface(f, p, o); };
  space.sides = [&](const Vec3& p, const Vec3& t) {
    const auto m = f.locate(p);
    const Vec3 n = m ? f.normal(m->triangle) : Vec3{0, 0, 1};
    const Vec3 across = glm::cross(n, t);
    if (!(glm::length(across) > 1e-12)) return std::vector<Vec3>{};
    const Vec3 a = glm::normalize(across);
    return std::vector<Vec3>{a, -a};
  };
  if (spacing.candidates < 1) throw std::invalid_argument("need candidates");
  return evenly_spaced(space, random_on_surface(f.mesh(), spacing.candidates, spacing.seed), separation, spacing);
}

}  // namespace cs::flow
