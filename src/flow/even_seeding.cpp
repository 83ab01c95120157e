#include "cs/flow/even_seeding.h"

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "cs/flow/seeding.h"

namespace cs::flow {
namespace {

// Points of the accepted lines in cells of the test distance, for "is anything near?".
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void add(const Vec3& p, int line) { cells_[key(cell_of(p))].push_back({p, line}); }
  // True if a point of a line other than `except` lies within `radius` (<= the cell size).
  [[nodiscard]] bool near(const Vec3& p, double radius, int except) const {
    const glm::ivec3 c = cell_of(p);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const auto& [q, line] : it->second)
            if (line != except && glm::length(q - p) < radius) return true;
        }
    return false;
  }

 private:
  glm::ivec3 cell_of(const Vec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static std::uint64_t key(const glm::ivec3& c) {
    const auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) & 0x1FFFFF; };
    return u(c.x) | (u(c.y) << 21) | (u(c.z) << 42);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::pair<Vec3, int>>> cells_;
};

// The longest run of the line's points around its seed that stays `radius` away from
// other lines.
FieldLine cut_near_others(const FieldLine& line, const PointGrid& grid, double radius, int self) {
  std::size_t lo = line.seed_index, hi = line.seed_index;
  while (lo > 0 && !grid.near(line.points[lo - 1], radius, self)) --lo;
  while (hi + 1 < line.points.size() && !grid.near(line.points[hi + 1], radius, self)) ++hi;
  FieldLine cut = line;
  const auto run = [&](const auto& per_point, auto& out) {  // the run's part of an array a point
    if (per_point.size() == line.points.size())
      out.assign(per_point.begin() + static_cast<std::ptrdiff_t>(lo), per_point.begin() + static_cast<std::ptrdiff_t>(hi + 1));
  };
  run(line.points, cut.points);
  run(line.times, cut.times);
  run(line.velocities, cut.velocities);
  run(line.speeds, cut.speeds);
  cut.seed_index = line.seed_index - lo;
  return cut;
}

}  // namespace

std::vector<FieldLine> evenly_spaced(const EvenSpace& space, const std::vector<Vec3>& candidates, double separation,
                                     const EvenSpacing& spacing) {
  if (!(spacing.test_ratio > 0 && spacing.test_ratio <= 1)) throw std::invalid_argument("test ratio must be in (0, 1]");
  if (!(separation > 0)) throw std::invalid_argument("separation must be positive");
  if (spacing.max_lines < 1) throw std::invalid_argument("need lines");
  const double test = separation * spacing.test_ratio;
  PointGrid grid(separation);
  std::vector<FieldLine> lines;
  std::vector<Vec3> queue;  // seeds next to accepted lines, one separation to the side
  std::size_t next_candidate = 0;
  while (static_cast<int>(lines.size()) < spacing.max_lines) {
    Vec3 seed;
    if (!queue.empty()) {
      seed = queue.back();
      queue.pop_back();
    } else if (next_candidate < candidates.size()) {
      seed = candidates[next_candidate++];
    } else {
      break;
    }
    const std::optional<Vec3> placed = space.place(seed);
    if (!placed || grid.near(*placed, separation, -1)) continue;
    const int id = static_cast<int>(lines.size());
    FieldLine line = cut_near_others(space.trace(*placed), grid, test, id);
    if (line.points.size() < 2) continue;
    for (const Vec3& p : line.points) grid.add(p, id);
    // New seeds beside the line: one separation off, across it.
    for (std::size_t i = 0; i + 1 < line.points.size(); i += 4) {
      const Vec3 t = line.points[i + 1] - line.points[i];
      if (!(glm::length(t) > 0)) continue;
      for (const Vec3& side : space.sides(line.points[i], glm::normalize(t))) queue.push_back(line.points[i] + separation * side);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<FieldLine> evenly_spaced_lines(const VectorField& field, const IntegrationOptions& options,
                                           const EvenSpacing& spacing) {
  const double diagonal = 2 * field.domain().radius();
  const double separation = spacing.separation > 0 ? spacing.separation : diagonal / 20;
  if (!(separation < diagonal)) throw std::invalid_argument("separation must be smaller than the domain");
  if (spacing.candidates < 1) throw std::invalid_argument("need candidates");
  IntegrationOptions o = options;
  // Points close enough together that a line cannot slip between two of them unseen.
  o.max_segment = o.max_segment > 0 ? std::min(o.max_segment, 0.25 * separation) : 0.25 * separation;
  EvenSpace space;
  space.place = [&](const Vec3& p) -> std::optional<Vec3> {
    if (!field.at(p, o.t0)) return std::nullopt;
    return p;
  };
  space.trace = [&](const Vec3& p) { return trace(field, p, o); };
  space.sides = [](const Vec3&, const Vec3& t) {
    Vec3 a = glm::cross(t, Vec3{0, 0, 1});
    if (glm::length(a) < 0.1) a = glm::cross(t, Vec3{1, 0, 0});
    a = glm::normalize(a);
    const Vec3 b = glm::normalize(glm::cross(t, a));
    return std::vector<Vec3>{a, -a, b, -b};
  };
  return evenly_spaced(space, random_in_box(field.domain(), spacing.candidates, spacing.seed), separation, spacing);
}

}  // namespace cs::flow
