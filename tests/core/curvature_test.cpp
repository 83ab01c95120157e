// Principal curvatures from derivatives and from tensors, against surfaces whose curvatures
// are known in closed form (sphere, cylinder, saddle, torus, a sphere in a skew
// parametrisation), the derived quantities' conventions, and the draft angle and classes.
#include <cs/core/curvature.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

namespace cs::core {
namespace {

// |a . b| = 1 within tol: the same direction up to sign.
void expect_parallel(const Vec3& a, const Vec3& b, double tol, const char* what) {
  EXPECT_NEAR(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 1.0, tol) << what;
}

struct Patch {
  Vec3 su, sv, suu, suv, svv, n;
};

// The sphere of radius r at (theta, phi), outward normal, optionally with phi = a + b and
// theta = a (a non-orthogonal parametrisation: F != 0).
Patch sphere_patch(double r, double a, double b, bool skew) {
  const double theta = a, phi = skew ? a + b : b;
  const Vec3 p = r * Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  const Vec3 st = r * Vec3{std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), -std::sin(theta)};
  const Vec3 sp = r * Vec3{-std::sin(theta) * std::sin(phi), std::sin(theta) * std::cos(phi), 0};
  const Vec3 stt = -p;
  const Vec3 stp = r * Vec3{-std::cos(theta) * std::sin(phi), std::cos(theta) * std::cos(phi), 0};
  const Vec3 spp = r * Vec3{-std::sin(theta) * std::cos(phi), -std::sin(theta) * std::sin(phi), 0};
  if (!skew) return {st, sp, stt, stp, spp, p / r};
  // S(a, b) = X(a, a + b): Sa = Xt + Xp, Sb = Xp, Saa = Xtt + 2 Xtp + Xpp, Sab = Xtp + Xpp, Sbb = Xpp.
  return {st + sp, sp, stt + 2.0 * stp + spp, stp + spp, spp, p / r};
}

TEST(Curvature, SphereIsUmbilicAtOneOverRadiusInAnyParametrisation) {
  for (bool skew : {false, true})
    for (double a : {0.3, 1.1, 2.5})
      for (double b : {0.0, 2.0, 4.0}) {
        const Patch q = sphere_patch(2.5, a, b, skew);
        const auto c = curvature_from_derivatives(q.su, q.sv, q.suu, q.suv, q.svv, q.n);
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->k1, 0.4, 1e-12);
        EXPECT_NEAR(c->k2, 0.4, 1e-12);
        EXPECT_NEAR(glm::dot(c->d1, q.n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(c->d1, c->d2), 0.0, 1e-12);
        // Seen against the inward normal the sphere bends towards it: negative.
        const auto inner = curvature_from_derivatives(q.su, q.sv, q.suu, q.suv, q.svv, -q.n);
        EXPECT_NEAR(inner->k1, -0.4, 1e-12);
      }
}

TEST(Curvature, CylinderBendsAroundItsAxisOnly) {
  const double r = 0.7, phi = 0.9;
  const Vec3 radial{std::cos(phi), std::sin(phi), 0};
  const Vec3 around{-std::sin(phi), std::cos(phi), 0};
  const auto c = curvature_from_derivatives(r * around, {0, 0, 1}, -r * radial, Vec3{0}, Vec3{0}, radial);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->k1, 1 / r, 1e-12);
  EXPECT_NEAR(c->k2, 0.0, 1e-12);
  expect_parallel(c->d1, around, 1e-12, "d1 around the axis");
  expect_parallel(c->d2, {0, 0, 1}, 1e-12, "d2 along the axis");
}

TEST(Curvature, SaddleHasOppositeCurvaturesAlongItsAxes) {
  // z = (x^2 - y^2) / 2 at the origin, normal up: along x it bends towards the normal.
  const auto c = curvature_from_derivatives({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, -1}, {0, 0, 1});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->k1, 1.0, 1e-12);
  EXPECT_NEAR(c->k2, -1.0, 1e-12);
  expect_parallel(c->d1, {0, 1, 0}, 1e-12, "d1");
  expect_parallel(c->d2, {1, 0, 0}, 1e-12, "d2");
  // Rotated by 45 degrees (z = x y): the same curvatures along the diagonals.
  const auto r = curvature_from_derivatives({1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(r->k1, 1.0, 1e-12);
  EXPECT_NEAR(r->k2, -1.0, 1e-12);
  expect_parallel(r->d1, {1, -1, 0}, 1e-12, "z = xy d1");
}

TEST(Curvature, TorusParametrisationMatchesTheClosedForm) {
  const double big = 1.3, small = 0.5;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(0, 2 * kPi);
  for (int k = 0; k < 50; ++k) {
    const double u = angle(rng), v = angle(rng);
    const Vec3 e{std::cos(u), std::sin(u), 0}, e_u{-std::sin(u), std::cos(u), 0};
    const Vec3 n = std::cos(v) * e + Vec3{0, 0, std::sin(v)};
    const Vec3 n_v = -std::sin(v) * e + Vec3{0, 0, std::cos(v)};
    const double w = big + small * std::cos(v);
    // S = w e + r sin(v) z
    const Vec3 su = w * e_u, sv = small * n_v, suu = -w * e, suv = -small * std::sin(v) * e_u, svv = -small * n;
    const auto c = curvature_from_derivatives(su, sv, suu, suv, svv, n);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->k1, 1 / small, 1e-9);
    EXPECT_NEAR(c->k2, std::cos(v) / w, 1e-9);
    expect_parallel(c->d1, n_v, 1e-9, "around the tube");
  }
}

TEST(Curvature, DegenerateTangentsHaveNone) {
  EXPECT_FALSE(curvature_from_derivatives({1, 0, 0}, {2, 0, 0}, {0, 0, 1}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}));
  EXPECT_FALSE(curvature_from_derivatives({1, 0, 0}, {0, 1, 0}, {0, 0, NAN}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}));
}

TEST(Curvature, TensorRoundTripsAndProjectsOntoTheTangentPlane) {
  Curvature c;
  c.k1 = 2.0, c.k2 = -0.5;
  const Vec3 n = glm::normalize(Vec3{0.3, -0.4, 0.8});
  c.d1 = glm::normalize(glm::cross(n, Vec3{1, 0, 0}));
  c.d2 = glm::cross(n, c.d1);
  const auto back = curvature_from_tensor(tensor_of(c), n);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->k1, 2.0, 1e-6);  // the tensor is single precision
  EXPECT_NEAR(back->k2, -0.5, 1e-6);
  expect_parallel(back->d1, c.d1, 1e-6, "d1");
  // The mean of two tensors at the same normal is the tensor of the mean curvatures.
  Curvature flat = c;
  flat.k1 = flat.k2 = 0;
  const auto mid = curvature_from_tensor(blend(tensor_of(c), tensor_of(flat), tensor_of(flat), 0.5, 0.5, 0), n);
  EXPECT_NEAR(mid->k1, 1.0, 1e-6);
  EXPECT_NEAR(mid->k2, -0.25, 1e-6);
  // Projected onto a tilted plane (an interpolated normal 10 degrees off): the tensor's
  // restriction there, e1^T T e1 and so on, computed here from the tensor itself.
  const Vec3 tilted = glm::normalize(n + std::tan(radians(10)) * c.d1);
  const auto on_tilted = curvature_from_tensor(tensor_of(c), tilted);
  const CurvatureTensor t = tensor_of(c);
  const double m[3][3] = {{t.xx, t.xy, t.xz}, {t.xy, t.yy, t.yz}, {t.xz, t.yz, t.zz}};
  const auto form = [&](const Vec3& a, const Vec3& b) {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) sum += a[i] * m[i][j] * b[j];
    return sum;
  };
  // The tilt turns d1 out of the plane: its projection is shortened by cos(10 deg).
  const Vec3 e1 = glm::normalize(c.d1 - glm::dot(c.d1, tilted) * tilted), e2 = glm::cross(tilted, e1);
  EXPECT_NEAR(on_tilted->k1 + on_tilted->k2, form(e1, e1) + form(e2, e2), 1e-6);  // the trace
  EXPECT_NEAR(on_tilted->k1 * on_tilted->k2, form(e1, e1) * form(e2, e2) - form(e1, e2) * form(e1, e2), 1e-6);
  EXPECT_NEAR(form(e1, e1), 2.0 * std::pow(std::cos(radians(10)), 2), 1e-6);
  CurvatureTensor bad = tensor_of(c);
  bad.xy = NAN;
  EXPECT_FALSE(curvature_from_tensor(bad, n));
}

TEST(Curvature, DerivedQuantitiesFollowTheirDefinitions) {
  const auto of = [](double k1, double k2, CurvatureQuantity q) {
    Curvature c;
    c.k1 = k1, c.k2 = k2;
    return value(c, q);
  };
  using Q = CurvatureQuantity;
  EXPECT_DOUBLE_EQ(of(3, -1, Q::Mean), 1.0);
  EXPECT_DOUBLE_EQ(of(3, -1, Q::Gauss), -3.0);
  EXPECT_DOUBLE_EQ(of(3, -4, Q::Radius), 0.25);
  EXPECT_TRUE(std::isinf(of(0, 0, Q::Radius)));
  EXPECT_DOUBLE_EQ(of(3, -1, Q::Curvedness), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(of(2, 2, Q::ShapeIndex), 1.0);     // cap
  EXPECT_DOUBLE_EQ(of(-2, -2, Q::ShapeIndex), -1.0);  // cup
  EXPECT_DOUBLE_EQ(of(1, -1, Q::ShapeIndex), 0.0);    // symmetric saddle
  EXPECT_DOUBLE_EQ(of(1, 0, Q::ShapeIndex), 0.5);     // ridge (a convex cylinder)
  EXPECT_DOUBLE_EQ(of(0, -1, Q::ShapeIndex), -0.5);   // rut
  EXPECT_TRUE(std::isnan(of(0, 0, Q::ShapeIndex)));
  for (const std::string& name : curvature_quantity_names())
    EXPECT_EQ(to_string(*curvature_quantity_from_string(name)), name);
  EXPECT_FALSE(curvature_quantity_from_string("total"));
}

TEST(Curvature, DraftAngleAndItsClasses) {
  const Vec3 pull{0, 0, 1};
  EXPECT_NEAR(degrees(draft_angle({0, 0, 1}, pull)), 90.0, 1e-12);
  EXPECT_NEAR(degrees(draft_angle({1, 0, 0}, pull)), 0.0, 1e-12);
  EXPECT_NEAR(degrees(draft_angle(glm::normalize(Vec3{1, 0, -1}), pull)), -45.0, 1e-12);
  EXPECT_NEAR(degrees(draft_angle({std::cos(radians(5)), 0, std::sin(radians(5))}, pull)), 5.0, 1e-9);
  const double a = radians(3);
  EXPECT_EQ(draft_class(radians(3.0001), a), DraftClass::Positive);
  EXPECT_EQ(draft_class(radians(-3.0001), a), DraftClass::Negative);
  EXPECT_EQ(draft_class(radians(2.9), a), DraftClass::InBetween);
  EXPECT_EQ(draft_class(radians(-0.5), a), DraftClass::InBetween);
  EXPECT_EQ(draft_class(radians(0.005), a), DraftClass::Vertical);
  EXPECT_EQ(draft_class(0.0, a), DraftClass::Vertical);
}

}  // namespace
}  // namespace cs::core
