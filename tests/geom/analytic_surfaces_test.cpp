#include <cs/geom/builtin_scenes.h>
#include <cs/geom/height_field.h>
#include <cs/geom/sphere.h>
#include <cs/geom/study_sphere.h>
#include <cs/geom/torus.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace cs::geom {
namespace {

Ray ray_towards(std::mt19937& rng, const Vec3& eye, double spread) {
  std::uniform_real_distribution<double> d(-spread, spread);
  return {eye, glm::normalize(Vec3{d(rng), d(rng), d(rng)} - eye)};
}

TEST(Sphere, HitsLieOnTheSphereWithOutwardNormal) {
  const Sphere s({0.5, 0, 0}, 2.0);
  std::mt19937 rng(31);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = ray_towards(rng, {0, 0, 10}, 3);
    const auto h = s.intersect(r, 0, INFINITY);
    if (!h) continue;
    ++hits;
    const Vec3 p = r.at(h->t);
    EXPECT_NEAR(glm::length(p - Vec3{0.5, 0, 0}), 2.0, 1e-12);
    EXPECT_NEAR(glm::length(h->normal - (p - Vec3{0.5, 0, 0}) / 2.0), 0, 1e-12);
    EXPECT_LT(glm::dot(h->normal, r.direction), 0);  // the near side
  }
  EXPECT_GT(hits, 500);
}

TEST(Sphere, FromInsideHitsTheFarSide) {
  const Sphere s;
  const auto h = s.intersect({Vec3{0}, Vec3{1, 0, 0}}, 0, INFINITY);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 1.0, 1e-15);
}

TEST(Torus, HitsLieOnTheTorusWithExactNormal) {
  const Torus t(1.0, 0.4);
  std::mt19937 rng(32);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = ray_towards(rng, {0.3, -3, 2.5}, 1.5);
    const auto h = t.intersect(r, 0, INFINITY);
    if (!h) continue;
    ++hits;
    const Vec3 p = r.at(h->t);
    // Implicit equation (|p_xy| - R)^2 + z^2 = r^2.
    const double q = std::hypot(p.x, p.y) - 1.0;
    EXPECT_NEAR(q * q + p.z * p.z, 0.16, 1e-10);
    // The normal points from the core circle to p.
    const Vec3 core = Vec3{p.x, p.y, 0} / std::hypot(p.x, p.y);
    EXPECT_NEAR(glm::length(h->normal - (p - core) / 0.4), 0, 1e-9);
  }
  EXPECT_GT(hits, 300);
}

TEST(Torus, RayThroughTheHoleMisses) {
  const Torus t(1.0, 0.4);
  EXPECT_FALSE(t.intersect({Vec3{0, 0, 5}, Vec3{0, 0, -1}}, 0, INFINITY));
  const auto h = t.intersect({Vec3{1, 0, 5}, Vec3{0, 0, -1}}, 0, INFINITY);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 4.6, 1e-10);
}

TEST(HeightField, HitsSatisfyTheHeightEquationWithExactNormal) {
  const HeightField hf(decaying_sinusoid, -3, 3, -3, 3, -0.21, 0.21,
                       sampled_max_slope(decaying_sinusoid, -3, 3, -3, 3));
  std::mt19937 rng(33);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Ray r = ray_towards(rng, {0, -5, 3}, 2.5);
    const auto h = hf.intersect(r, 0, INFINITY);
    if (!h) continue;
    ++hits;
    const Vec3 p = r.at(h->t);
    const HeightSample s = decaying_sinusoid(p.x, p.y);
    EXPECT_NEAR(p.z, s.z, 1e-10);
    EXPECT_NEAR(glm::length(h->normal - glm::normalize(Vec3{-s.dz_dx, -s.dz_dy, 1})), 0, 1e-9);
  }
  EXPECT_GT(hits, 500);
}

TEST(HeightField, FindsTheFirstOfSeveralCrossings) {
  // A steep ripple seen at a grazing angle: the first crossing must be found, not a later one.
  const auto ripple = [](double x, double) { return HeightSample{0.3 * std::sin(8 * x), 2.4 * std::cos(8 * x), 0}; };
  const HeightField hf(ripple, -2, 2, -1, 1, -0.31, 0.31, 2.4);
  const Ray r{{-2, 0, 0.35}, glm::normalize(Vec3{1, 0, -0.1})};
  const auto h = hf.intersect(r, 0, INFINITY);
  ASSERT_TRUE(h);
  // March finely to find the true first crossing.
  double t = 0;
  while (r.at(t).z > 0.3 * std::sin(8 * r.at(t).x)) t += 1e-5;
  EXPECT_NEAR(h->t, t, 2e-5);
}

TEST(StudySphere, NormalIsTiltedInsideThePatchOnly) {
  StudyPatch patch;
  patch.latitude = 0;
  patch.longitude = 0;
  patch.orientation = 0;
  patch.tilt = core::radians(5);
  const StudySphere s(patch);
  const Vec3 centre{0, 0, 1};
  EXPECT_TRUE(s.inside_patch(centre));
  EXPECT_NEAR(std::acos(glm::dot(s.normal(centre), centre)), core::radians(5), 1e-12);
  const Vec3 outside = glm::normalize(Vec3{0.0, 0.3, 1});
  EXPECT_FALSE(s.inside_patch(outside));
  EXPECT_EQ(s.normal(outside), outside);
}

TEST(StudySphere, LineIsThirtyDegreesLongAndThin) {
  StudyPatch patch;
  patch.latitude = 0, patch.longitude = 0, patch.orientation = 0;
  patch.type = Imperfection::Line;
  const StudySphere s(patch);
  int along = 0, across = 0;
  for (double deg = -40; deg <= 40; deg += 0.1) {
    const double a = core::radians(deg);
    // With orientation 0 the line runs along e1; find e1 by probing both tangents.
    along += s.inside_patch({std::sin(a), 0, std::cos(a)}) ? 1 : 0;
    across += s.inside_patch({0, std::sin(a), std::cos(a)}) ? 1 : 0;
  }
  const int longer = std::max(along, across), shorter = std::min(along, across);
  EXPECT_NEAR(longer * 0.1, 30.0, 0.2);
  EXPECT_NEAR(shorter * 0.1, 1.5, 0.2);
}

TEST(StudySphere, TriangleSidesAreUnderTenDegrees) {
  StudyPatch patch;
  patch.latitude = 0, patch.longitude = 0;
  patch.type = Imperfection::Triangle;
  const StudySphere s(patch);
  double extent = 0;
  for (double deg = -10; deg <= 10; deg += 0.05)
    for (double deg2 = -10; deg2 <= 10; deg2 += 0.05) {
      const Vec3 p = glm::normalize(Vec3{std::tan(core::radians(deg)), std::tan(core::radians(deg2)), 1});
      if (s.inside_patch(p)) extent = std::max(extent, std::hypot(deg, deg2));
    }
  EXPECT_GT(extent, 3.0);
  EXPECT_LT(extent, 10.0);
}

TEST(StudySphere, SeedDrawsRepeatablePatchesFacingTheCamera) {
  const StudyPatch a = random_study_patch(Imperfection::Triangle, 0.1, 42);
  const StudyPatch b = random_study_patch(Imperfection::Triangle, 0.1, 42);
  const StudyPatch c = random_study_patch(Imperfection::Triangle, 0.1, 43);
  EXPECT_EQ(a.latitude, b.latitude);
  EXPECT_EQ(a.orientation, b.orientation);
  EXPECT_NE(a.longitude, c.longitude);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const StudyPatch p = random_study_patch(Imperfection::Line, 0.1, seed);
    const double cos_to_z = std::cos(p.latitude) * std::cos(p.longitude);
    EXPECT_GE(cos_to_z, std::cos(core::radians(50)) - 1e-12) << seed;
  }
}

}  // namespace
}  // namespace cs::geom
