// Flow on surfaces: lines traced across the triangles of a closed sphere and a flat sheet,
// against their closed-form paths (circles of latitude, straight lines, the flow to a pole).
#include <cs/flow/analytic_fields.h>
#include <cs/flow/surface_flow.h>
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace cs::flow {
namespace {

// A unit sphere whose triangles share every edge (one vertex at each pole, the seam closed).
std::shared_ptr<geom::TriangleMesh> closed_sphere(int stacks, int slices) {
  auto m = std::make_shared<geom::TriangleMesh>();
  m->positions.emplace_back(0, 0, 1);
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = core::kPi * i / stacks, ph = 2 * core::kPi * j / slices;
      m->positions.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  m->positions.emplace_back(0, 0, -1);
  const auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
  const auto south = static_cast<std::uint32_t>(m->positions.size() - 1);
  for (int j = 0; j < slices; ++j) {
    m->indices.insert(m->indices.end(), {0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i)
      m->indices.insert(m->indices.end(), {ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    m->indices.insert(m->indices.end(), {ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
  }
  geom::compute_vertex_normals(*m);
  return m;
}

// A flat sheet [0, 2] x [0, 1] at z = 0 of n x n/2 squares, two triangles each.
std::shared_ptr<geom::TriangleMesh> sheet(int n) {
  auto m = std::make_shared<geom::TriangleMesh>();
  const int nx = n, ny = n / 2;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m->positions.emplace_back(2.0 * i / nx, 1.0 * j / ny, 0);
  const auto v = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m->indices.insert(m->indices.end(), {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1)});
  return m;
}

// Rotation about z: tangential on the sphere; its lines are the circles of latitude.
struct Spin final : VectorField {
  std::optional<Vec3> at(const Vec3& p, double) const override { return Vec3{-p.y, p.x, 0}; }
  geom::Bounds domain() const override { return {{-2, -2, -2}, {2, 2, 2}}; }
  std::string name() const override { return "spin"; }
};

TEST(SurfaceFlow, LinesOfARotationAreCirclesOfLatitude) {
  const auto mesh = closed_sphere(40, 80);
  const SurfaceField f = SurfaceField::sampled(mesh, Spin{}, 0);
  SurfaceTraceOptions o;
  o.direction = Direction::Forward;
  o.step = 0.01;
  const double lat = core::radians(35), z0 = std::sin(lat);
  const Vec3 seed{std::cos(lat), 0, z0};
  o.max_length = 2 * core::kPi * std::cos(lat) * 0.999;  // once round
  const FieldLine line = trace_on_surface(f, seed, o);
  EXPECT_EQ(line.forward_end, Termination::MaxLength);
  ASSERT_GT(line.points.size(), 300u);
  double worst = 0;
  for (const Vec3& p : line.points) worst = std::max(worst, std::abs(p.z - line.points.front().z));
  // The mesh's chords sit inside the sphere by up to 1 - cos(pi / 80) = 8e-4; the line keeps
  // its height to well within a triangle.
  EXPECT_LT(worst, 5e-3);
  // Round once: it ends beside its start (it crossed some 80 triangles' worth of edges).
  EXPECT_LT(glm::length(line.points.back() - line.points.front()), 0.03);
  // Counter-clockwise seen from +z, as the field turns.
  EXPECT_GT(line.points[10].y, 0);
  // Its velocities are the surface field it follows, and their lengths its speeds: the
  // rotation's, interpolated inside the sphere's triangles and projected onto their planes.
  ASSERT_EQ(line.velocities.size(), line.points.size());
  ASSERT_EQ(line.speeds.size(), line.points.size());
  double worst_speed = 0, worst_turn = 1;
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    const Vec3 v = line.velocities[i], exact = *Spin{}.at(line.points[i], 0);
    worst_speed = std::max(worst_speed, std::abs(glm::length(v) - glm::length(exact)));
    worst_turn = std::min(worst_turn, glm::dot(glm::normalize(v), glm::normalize(exact)));
    EXPECT_DOUBLE_EQ(line.speeds[i], glm::length(v)) << i;
  }
  // Seen: 4.4e-4 (the chords' depth is 8e-4) and 1.9 degrees (the triangles' planes tilt
  // up to pi / 40 = 4.5 degrees from the sphere's).
  EXPECT_LT(worst_speed, 2e-3);
  EXPECT_GT(worst_turn, std::cos(core::radians(3.0)));
}

TEST(SurfaceFlow, AProjectedUpdraftFlowsToThePoleAndStops) {
  struct Up final : VectorField {
    std::optional<Vec3> at(const Vec3&, double) const override { return Vec3{0, 0, 1}; }
    geom::Bounds domain() const override { return {{-2, -2, -2}, {2, 2, 2}}; }
    std::string name() const override { return "up"; }
  };
  const SurfaceField f = SurfaceField::sampled(closed_sphere(30, 60), Up{}, 0);
  SurfaceTraceOptions o;
  o.direction = Direction::Forward;
  o.step = 0.01;
  const FieldLine line = trace_on_surface(f, {1, 0, 0}, o);
  // Along a meridian (y stays 0) to the pole, a sink of the tangential field, where the line
  // stops advancing and ends as stagnant (not circling there to its length limit).
  EXPECT_GT(line.points.back().z, 0.97);
  for (const Vec3& p : line.points) EXPECT_LT(std::abs(p.y), 0.02);
  EXPECT_EQ(line.forward_end, Termination::Stagnation);
  EXPECT_LT(line.points.size(), 300u);  // a quarter circle is 157 steps
}

TEST(SurfaceFlow, LinesOnASheetAreStraightAndEndAtItsBoundary) {
  const auto mesh = sheet(40);
  const std::vector<Vec3> v(mesh->positions.size(), glm::normalize(Vec3{1, 0.3, 0.5}));  // z is projected away
  const SurfaceField f(mesh, v);
  SurfaceTraceOptions o;
  o.step = 0.013;
  const FieldLine line = trace_on_surface(f, {0.5, 0.4, 0.2}, o);  // the seed is put onto the sheet
  EXPECT_EQ(line.forward_end, Termination::DomainExit);
  EXPECT_EQ(line.backward_end, Termination::DomainExit);
  const Vec3 a = line.points.front(), b = line.points.back();
  // From boundary to boundary through (0.5, 0.4) with slope 0.3: y = 0.4 + 0.3 (x - 0.5).
  for (const Vec3& p : line.points) {
    EXPECT_NEAR(p.y, 0.4 + 0.3 * (p.x - 0.5), 1e-6);
    EXPECT_NEAR(p.z, 0, 1e-12);
  }
  EXPECT_NEAR(a.x, 0, 1e-6);           // left edge
  EXPECT_NEAR(b.x, 2, 1e-6);           // right edge, at y = 0.85
  EXPECT_NEAR(line.points[line.seed_index].y, 0.4, 1e-9);
  // A vanishing field stops lines where they start.
  const SurfaceField still(mesh, std::vector<Vec3>(mesh->positions.size(), Vec3{0}));
  const FieldLine none = trace_on_surface(still, {1, 0.5, 0}, o);
  EXPECT_EQ(none.points.size(), 1u);
  EXPECT_EQ(none.forward_end, Termination::Stagnation);
  EXPECT_THROW(SurfaceField(mesh, std::vector<Vec3>(3)), std::invalid_argument);
}

TEST(SurfaceFlow, RandomSeedsLieOnTheSurfaceAndEvenLinesKeepTheirDistance) {
  const auto mesh = closed_sphere(30, 60);
  const std::vector<Vec3> seeds = random_on_surface(*mesh, 500, 3);
  ASSERT_EQ(seeds.size(), 500u);
  for (const Vec3& p : seeds) EXPECT_NEAR(glm::length(p), 1.0, 3e-3);
  EXPECT_EQ(seeds, random_on_surface(*mesh, 500, 3));
  // Area-weighted: as many in the northern as in the southern half, within noise.
  int north = 0;
  for (const Vec3& p : seeds) north += p.z > 0;
  EXPECT_NEAR(north, 250, 45);

  const SurfaceField f = SurfaceField::sampled(mesh, Spin{}, 0);
  EvenSpacing e;
  e.separation = 0.2;
  const std::vector<FieldLine> lines = evenly_spaced_on_surface(f, {}, e);
  // Circles of latitude 0.2 apart from pole to pole: about pi / 0.2 = 15 of them.
  EXPECT_GE(lines.size(), 10u);
  EXPECT_LE(lines.size(), 24u);
  // No two lines come closer than the test distance (half the separation), but for a
  // point's worth of slack.
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j)
      for (const Vec3& p : lines[i].points)
        for (std::size_t k = 0; k < lines[j].points.size(); k += 3)
          ASSERT_GT(glm::length(p - lines[j].points[k]), 0.5 * e.separation - 0.06) << i << " " << j;
}

TEST(SurfaceFlow, SamplingStepsOffTheSurfaceWhereTheFieldIsMasked) {
  // A field defined only outside radius 1.004 (a body's masked cells): the sampler finds it
  // just off the unit sphere.
  struct Outside final : VectorField {
    std::optional<Vec3> at(const Vec3& p, double) const override {
      if (glm::length(p) < 1.004) return std::nullopt;
      return Vec3{-p.y, p.x, 0};
    }
    geom::Bounds domain() const override { return {{-2, -2, -2}, {2, 2, 2}}; }
    std::string name() const override { return "outside"; }
  };
  const SurfaceField f = SurfaceField::sampled(closed_sphere(20, 40), Outside{}, 0);
  const auto m = f.locate({1, 0, 0});
  ASSERT_TRUE(m);
  EXPECT_GT(glm::length(f.at(*m)), 0.9);
}

}  // namespace
}  // namespace cs::flow
