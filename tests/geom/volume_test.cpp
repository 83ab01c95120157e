// Scalar volumes and their isosurfaces: trilinear sampling and gradients through an affine
// (rotated, anisotropic) index-to-world map; the sphere distance field's isosurface against
// the unit sphere; Marschner-Lobb's at 0.5 against the closed-form signal.
#include <cs/geom/iso_surface.h>
#include <cs/geom/scalar_volume.h>
#include <cs/geom/transfer_function.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace cs::geom {
namespace {

TEST(ScalarVolume, LinearFieldsAndTheirGradientsAreExactThroughAnAffineMap) {
  // world = R S (i, j, k) + t: a rotation about (1, 1, 0), voxel sizes 0.5, 1, 2.
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(1, -2, 3));
  m = glm::rotate(m, 0.7, glm::normalize(glm::dvec3(1, 1, 0)));
  m = glm::scale(m, glm::dvec3(0.5, 1, 2));
  const glm::ivec3 n{5, 4, 3};
  const Vec3 a{0.3, -1.2, 2.0};  // f(world) = a . world + 4
  std::vector<float> v;
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i) v.push_back(static_cast<float>(glm::dot(a, Vec3(m * glm::dvec4(i, j, k, 1))) + 4));
  const ScalarVolume vol(n, v, m, "linear");
  for (const Vec3 g : {Vec3{0.5, 0.5, 0.5}, Vec3{3.9, 2.2, 1.7}, Vec3{0, 3, 2}}) {
    const Vec3 w(m * glm::dvec4(g, 1));
    ASSERT_TRUE(vol.at_index(g));
    EXPECT_NEAR(*vol.at_index(g), glm::dot(a, w) + 4, 1e-4);
    EXPECT_LT(glm::length(vol.gradient_at_index(g) - a), 1e-4);
  }
  EXPECT_FALSE(vol.at_index({-0.1, 1, 1}));
  EXPECT_FALSE(vol.at_index({1, 1, 2.01}));
  EXPECT_THROW(ScalarVolume({2, 2, 2}, std::vector<float>(7), m, "short"), std::invalid_argument);
  EXPECT_THROW(ScalarVolume({2, 2, 2}, std::vector<float>(8), glm::dmat4(0.0), "singular"), std::invalid_argument);
}

TEST(ScalarVolume, PrecomputedAndSobelGradientsAreExactOnLinearFieldsAndSobelSmoothsNoise) {
  glm::dmat4 m = glm::rotate(glm::scale(glm::dmat4(1.0), glm::dvec3(0.5, 1, 2)), 0.4, glm::dvec3(0, 0, 1));
  const glm::ivec3 n{6, 5, 4};
  const Vec3 a{0.3, -1.2, 2.0};
  std::vector<float> v;
  for (int k = 0; k < n.z; ++k)
    for (int j = 0; j < n.y; ++j)
      for (int i = 0; i < n.x; ++i) v.push_back(static_cast<float>(glm::dot(a, Vec3(m * glm::dvec4(i, j, k, 1)))));
  for (GradientFilter f : {GradientFilter::CentralPrecomputed, GradientFilter::Sobel}) {
    ScalarVolume vol(n, v, m, "linear");
    vol.set_gradient_filter(f);
    ASSERT_EQ(vol.stored_gradients().size(), v.size());
    // Everywhere, the borders (one-sided differences) included.
    for (const Vec3 g : {Vec3{0, 0, 0}, Vec3{2.5, 1.25, 0.75}, Vec3{5, 4, 3}, Vec3{4.9, 0.1, 2.6}})
      EXPECT_LT(glm::length(vol.gradient_at_index(g) - a), 1e-4) << static_cast<int>(f);
    vol.set_gradient_filter(GradientFilter::Central);
    EXPECT_TRUE(vol.stored_gradients().empty());
  }
  // White noise: Sobel averages nine differences across each axis, so its gradients vary
  // less than central differences' (by about 3x in variance for independent samples).
  std::mt19937 rng(5);
  std::normal_distribution<float> noise;
  const glm::ivec3 big{24, 24, 24};
  std::vector<float> w(static_cast<std::size_t>(big.x) * big.y * big.z);
  for (float& x : w) x = noise(rng);
  double var[2] = {0, 0};
  int i = 0;
  for (GradientFilter f : {GradientFilter::CentralPrecomputed, GradientFilter::Sobel}) {
    ScalarVolume vol(big, w, glm::dmat4(1.0), "noise");
    vol.set_gradient_filter(f);
    for (int z = 4; z < 20; ++z)
      for (int y = 4; y < 20; ++y)
        for (int x = 4; x < 20; ++x) var[i] += glm::dot(vol.index_gradient({x, y, z}), vol.index_gradient({x, y, z}));
    ++i;
  }
  EXPECT_LT(var[1], 0.5 * var[0]);
  EXPECT_EQ(parse_gradient_filter("sobel"), GradientFilter::Sobel);
  EXPECT_EQ(parse_gradient_filter("central-precomputed"), GradientFilter::CentralPrecomputed);
  EXPECT_FALSE(parse_gradient_filter("prewitt"));
}

TEST(ScalarVolume, IntegerCodingFindsCodesOfEightAndSixteenBits) {
  const glm::ivec3 n{2, 2, 2};
  const auto volume = [&](std::vector<float> v, double step = 0) {
    ScalarVolume vol(n, std::move(v), glm::dmat4(1.0), "codes");
    vol.set_value_step(step);
    return integer_coding(vol);
  };
  // CT in Hounsfield units: int16 with an intercept of -1024.
  auto c = volume({-1024, -1000, 0, 1, 2, 3000, 5, 7});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->bits, 16);
  EXPECT_EQ(c->offset, -1024);
  EXPECT_EQ(c->scale, 1);
  c = volume({0, 255, 3, 4, 5, 6, 7, 8});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->bits, 8);
  // Integers times a slope of 0.25 (as NIfTI's scl_slope): found through the value step.
  c = volume({0.25, 0.5, 100.75, 0, 1, 2, 3, 4}, 0.25);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->scale, 0.25);
  EXPECT_EQ(c->bits, 16);
  EXPECT_FALSE(volume({0.25, 0.5, 100.75, 0, 1, 2, 3, 4}));  // without the step: not integers
  EXPECT_FALSE(volume({0, 70000, 1, 2, 3, 4, 5, 6}));          // beyond 16 bits
  EXPECT_FALSE(volume({0, 0.5f, 1, 2, 3, 4, 5, 6}));
}

TEST(TransferFunction, MaxOpacityOverARangeIsTheLargestOfDenseSamples) {
  // A transparent start, a peak in the middle, a plateau at the end, over the window [10, 20].
  const TransferFunction tf({{0, {0, 0, 0}, 0}, {0.3, {1, 0, 0}, 0}, {0.5, {1, 1, 0}, 0.8}, {0.7, {1, 1, 1}, 0.1}, {1, {1, 1, 1}, 0.1}},
                            10, 20);
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{10, 12.9}, {10, 13.5}, {14.2, 14.8}, {16, 25}, {0, 30}, {4, 9}}) {
    double dense = 0;
    for (int i = 0; i <= 10000; ++i) dense = std::max(dense, tf.at(lo + (hi - lo) * i / 10000.0).opacity);
    EXPECT_NEAR(tf.max_opacity(lo, hi), dense, 1e-3) << lo << " " << hi;
  }
  EXPECT_EQ(tf.max_opacity(10, 12.9), 0);  // wholly transparent: skipped by DVR
}

TEST(IsoSurface, TheSphereDistanceFieldGivesTheUnitSphere) {
  const auto vol = std::make_shared<ScalarVolume>(*analytic_volume("sphere-sdf", 64));
  const IsoSurface iso(vol, 0.0);
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  double worst_radius = 0, worst_angle = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 aim = glm::normalize(Vec3{g(rng), g(rng), g(rng)});
    const Vec3 origin = 4.0 * glm::normalize(Vec3{g(rng), g(rng), g(rng)});
    const Vec3 target = 0.5 * aim;  // inside the sphere: every ray hits
    const Ray ray{origin, glm::normalize(target - origin)};
    const auto hit = iso.intersect(ray, 0, 100);
    ASSERT_TRUE(hit) << i;
    const Vec3 p = ray.origin + hit->t * ray.direction;
    worst_radius = std::max(worst_radius, std::abs(glm::length(p) - 1));
    worst_angle = std::max(worst_angle, std::acos(std::clamp(glm::dot(hit->normal, glm::normalize(p)), -1.0, 1.0)));
  }
  // Voxels of h = 3/63: trilinear error of |p| - 1 is below h^2 / (8 r) per axis (3e-4 each).
  EXPECT_LT(worst_radius, 1e-3);
  EXPECT_LT(worst_angle, 0.02);  // radians: half-voxel central differences of the trilinear field
  EXPECT_FALSE(iso.intersect({{4, 4, 4}, glm::normalize(Vec3{1, 0, 0})}, 0, 100));  // misses the box
}

TEST(IsoSurface, MarschnerLobbAtHalfLiesWithinTheTrilinearErrorBound) {
  // The classic test: f_M = 6, alpha = 0.25 sampled on 64^3 over [-1, 1]^3 (voxel h = 2/63).
  // Trilinear interpolation errs by at most (h^2 / 8) (|f_xx| + |f_yy| + |f_zz|), so a hit
  // lies within that error over |grad f| of the true surface. Checked per hit with the
  // second derivatives at the hit (they vary inside a voxel: a factor 2 of slack), and on
  // average to a quarter voxel.
  const auto vol = std::make_shared<ScalarVolume>(*analytic_volume("marschner-lobb", 64));
  const IsoSurface iso(vol, 0.5);
  const double h = 2.0 / 63;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  double sum = 0;
  int hits = 0, outside_bound = 0;
  const auto f = marschner_lobb;
  for (int i = 0; i < 300; ++i) {
    const Ray ray{{u(rng), u(rng), 3}, {0, 0, -1}};
    const auto hit = iso.intersect(ray, 0, 100);
    if (!hit) continue;
    const Vec3 p = ray.origin + hit->t * ray.direction;
    const double e = 1e-4;
    Vec3 grad, second;
    for (int a = 0; a < 3; ++a) {
      Vec3 d{0};
      d[a] = e;
      grad[a] = (f(p + d) - f(p - d)) / (2 * e);
      second[a] = (f(p + d) - 2 * f(p) + f(p - d)) / (e * e);
    }
    const double distance = std::abs(f(p) - 0.5) / glm::length(grad);
    const double bound = h * h / 8 * (std::abs(second.x) + std::abs(second.y) + std::abs(second.z)) / glm::length(grad);
    sum += distance;
    outside_bound += distance > 2 * bound + 1e-4;
    ++hits;
  }
  ASSERT_GT(hits, 250);
  EXPECT_LT(outside_bound, hits / 20) << "hits beyond the trilinear error bound";
  EXPECT_LT(sum / hits, 0.25 * h) << "mean distance to the true surface";
}

}  // namespace
}  // namespace cs::geom
