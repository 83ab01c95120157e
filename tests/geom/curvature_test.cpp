// Closed-form curvatures of the analytic surfaces against the Weingarten map measured
// independently (central differences of their normals along the principal directions),
// the height fields' second derivatives against differences of their first, and the mesh
// estimator against a torus' closed form.
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/height_field.h>
#include <cs/geom/mesh_curvature.h>
#include <cs/geom/sphere.h>
#include <cs/geom/torus.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <glm/geometric.hpp>

#include "support/torus_behind_mesh.h"

namespace cs::geom {
namespace {

// With our sign (positive where the surface bends away from the outward normal) the normal
// turns towards the direction of travel: dN/ds along d_i is k_i d_i.
// `tol`: central differences with h = 1e-5 of normals of order 1 leave a truncation error
// of ~1e-10 (times the normal's third derivative) and a rounding error of ~1e-11 (1e-16 /
// 1e-5); the callers' tolerances (1e-6 sphere, 1e-5 torus, 1e-4 height fields, whose
// normals come from first derivatives that are sums of products) are far above those and
// far below a wrong curvature.
void expect_weingarten(const std::function<Vec3(const Vec3&)>& normal_at, const Vec3& p, const core::Curvature& c,
                       double tol) {
  const double h = 1e-5;
  for (const auto& [d, k] : {std::pair{c.d1, c.k1}, std::pair{c.d2, c.k2}}) {
    const Vec3 dn = (normal_at(p + h * d) - normal_at(p - h * d)) / (2 * h);
    EXPECT_NEAR(glm::dot(dn, d), k, tol) << "at " << p.x << "," << p.y << "," << p.z;
    EXPECT_NEAR(glm::length(dn - k * d), 0.0, tol) << "a principal direction";
  }
  EXPECT_GE(c.k1, c.k2);
}

TEST(AnalyticCurvature, SphereAndTorusMatchTheirWeingartenMap) {
  const Sphere sphere({0.2, 0, 0}, 1.5);
  const Torus torus(1.0, 0.4);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    const Ray ray{{0.3, -4, 2.5}, glm::normalize(Vec3{d(rng), d(rng), d(rng)} * 1.2 - Vec3{0.3, -4, 2.5})};
    if (auto h = sphere.intersect(ray, 0, 100)) {
      const Vec3 p = ray.at(h->t);
      const auto c = sphere.curvature(p);
      ASSERT_TRUE(c);
      EXPECT_NEAR(c->k1, 1 / 1.5, 1e-12);
      expect_weingarten([](const Vec3& q) { return glm::normalize(q - Vec3{0.2, 0, 0}); }, p, *c, 1e-6);
      ++hits;
    }
    if (auto h = torus.intersect(ray, 0, 100)) {
      const Vec3 p = ray.at(h->t);
      const auto c = torus.curvature(p);
      ASSERT_TRUE(c);
      expect_weingarten([&](const Vec3& q) { return torus.normal(q); }, p, *c, 1e-5);
      ++hits;
    }
  }
  EXPECT_GT(hits, 300);
}

// The unit normal of z = f(x, y) from f's first derivatives only.
Vec3 height_normal(const HeightFunction& f, const Vec3& q) {
  const HeightSample s = f(q.x, q.y);
  return glm::normalize(Vec3{-s.dz_dx, -s.dz_dy, 1});
}

// At random points of [x0, x1] x [y0, y1]. The finite differences' tolerances: steps of
// 1e-6 on functions of order 1 leave a truncation error of ~1e-12 and a rounding error of
// ~1e-10 (1e-16 / 1e-6): 1e-5 is far above both and far below any wrong second derivative.
void expect_height_field_curvature(const HeightFunction& f, double x0, double x1, double y0, double y1, int seed) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  const HeightField field(f, x0, x1, y0, y1, -2, 2, 10);
  for (int k = 0; k < 200; ++k) {
    const double x = ux(rng), y = uy(rng);
    const HeightSample s = f(x, y);
    // Second derivatives against central differences of the first.
    const double h = 1e-6;
    const HeightSample px = f(x + h, y), mx = f(x - h, y), py = f(x, y + h), my = f(x, y - h);
    EXPECT_NEAR(s.d2z_dxx, (px.dz_dx - mx.dz_dx) / (2 * h), 1e-5);
    EXPECT_NEAR(s.d2z_dxy, (py.dz_dx - my.dz_dx) / (2 * h), 1e-5);
    EXPECT_NEAR(s.d2z_dxy, (px.dz_dy - mx.dz_dy) / (2 * h), 1e-5);
    EXPECT_NEAR(s.d2z_dyy, (py.dz_dy - my.dz_dy) / (2 * h), 1e-5);
    const Vec3 p{x, y, s.z};
    const auto c = field.curvature(p);
    ASSERT_TRUE(c);
    // A step along a tangent d moves (x, y) by d's own x and y (to first order).
    expect_weingarten([&](const Vec3& q) { return height_normal(f, q); }, p, *c, 1e-4);
  }
}

TEST(AnalyticCurvature, HeightFieldsMatchTheirWeingartenMap) {
  expect_height_field_curvature(decaying_sinusoid, -2, 2, -2, 2, 1);
  // The blend scene across its step (x in [-0.5, 0.5]) away from the G1 arcs' joints
  // (x = -0.5, 0, 0.5), where curvature jumps: the pure G1 half (y < -0.5), the seam
  // where the halves merge, the pure G2 half (y > 0.5).
  const auto blend = builtin_scene("blend");
  ASSERT_TRUE(blend);
  const auto* field = dynamic_cast<const HeightField*>(blend->surfaces.at(0).get());
  ASSERT_TRUE(field);
  const HeightFunction f = [field](double x, double y) { return field->sample(x, y); };
  int seed = 2;
  for (const auto& [y0, y1] : {std::pair{-1.9, -0.55}, std::pair{-0.45, 0.45}, std::pair{0.55, 1.9}}) {
    expect_height_field_curvature(f, 0.05, 0.45, y0, y1, seed++);
    expect_height_field_curvature(f, -0.45, -0.05, y0, y1, seed++);
  }
}

TEST(AnalyticCurvature, TheBlendsG1HalfJumpsAndItsG2HalfDoesNot) {
  const auto blend = builtin_scene("blend");
  const auto& field = *blend->surfaces.at(0);
  const auto k_across = [&](double x, double y) {
    const double z = dynamic_cast<const HeightField&>(field).sample(x, y).z;
    return field.curvature({x, y, z})->k1 + field.curvature({x, y, z})->k2;  // 2H: one of them is ~0
  };
  // G1 (y well below the seam): the arc's curvature 1/rho on one side of x = 0.5, 0 on the other.
  EXPECT_GT(std::abs(k_across(0.499999, -1.5) - k_across(0.500001, -1.5)), 1.0);
  // G2 (y well above): continuous, zero at the ends.
  EXPECT_LT(std::abs(k_across(0.499999, 1.5) - k_across(0.500001, 1.5)), 1e-3);
}

// Relative errors of the estimated k1 and k2 on a torus mesh against the closed form.
struct EstimateError {
  double median = 0, p95 = 0;
  int missing = 0;
};

EstimateError torus_estimate_error(int rings, int sides) {
  const TriangleMesh mesh = tessellate_torus(1.0, 0.4, rings, sides);
  const auto tensors = estimate_vertex_curvature(mesh);
  const Torus torus(1.0, 0.4);
  std::vector<double> errors;
  EstimateError e;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 p = mesh.positions[v];
    const auto est = core::curvature_from_tensor(tensors[v], Vec3(mesh.normals[v]));
    if (!est) {
      ++e.missing;
      continue;
    }
    const auto exact = torus.curvature(p);
    // Relative to the larger curvature (k2 passes through zero on the top circle).
    const double scale = std::max(std::abs(exact->k1), std::abs(exact->k2));
    errors.push_back(std::max(std::abs(est->k1 - exact->k1), std::abs(est->k2 - exact->k2)) / scale);
  }
  std::sort(errors.begin(), errors.end());
  e.median = errors[errors.size() / 2];
  e.p95 = errors[errors.size() * 95 / 100];
  return e;
}

TEST(MeshCurvature, JetFitsOnATorusConvergeToTheClosedForm) {
  const EstimateError coarse = torus_estimate_error(64, 26), fine = torus_estimate_error(256, 102);
  EXPECT_EQ(coarse.missing, 0);
  EXPECT_EQ(fine.missing, 0);
  // A cubic jet on a regular grid: the error falls with the square of the edge length (4x
  // finer, about 16x smaller); asked for 6x, which a first-order estimate cannot reach.
  EXPECT_LT(fine.median * 6, coarse.median) << coarse.median << " -> " << fine.median;
  // Measured: median 6.6e-2 -> 4.1e-3, p95 4.4e-3 on the finer (52k triangles); the bound
  // leaves room for rounding, not for a worse estimator.
  EXPECT_LT(fine.p95, 6e-3) << "median " << coarse.median << " -> " << fine.median << ", p95 " << coarse.p95;
}

TEST(MeshCurvature, SignFollowsTheVertexNormals) {
  const TriangleMesh sphere = tessellate_sphere({0, 0, 0}, 2.0, 40, 80);
  TriangleMesh welded = sphere;
  weld_vertices(welded);
  const auto t = estimate_vertex_curvature(welded);
  const std::size_t v = welded.positions.size() / 2;  // on the equator, away from the poles
  const auto c = core::curvature_from_tensor(t[v], Vec3(welded.normals[v]));
  ASSERT_TRUE(c);
  // 0.01: a fit on a 40 x 80 sphere mesh is within ~1% (the torus' at a similar size).
  EXPECT_NEAR(c->k1, 0.5, 0.01);
  EXPECT_NEAR(c->k2, 0.5, 0.01);
  TriangleMesh inside = welded;
  for (auto& n : inside.normals) n = -n;
  const auto ci = core::curvature_from_tensor(estimate_vertex_curvature(inside)[v], -Vec3(welded.normals[v]));
  EXPECT_NEAR(ci->k1, -0.5, 0.01);
}

TEST(MeshCurvature, TooFewNeighboursGiveNoEstimateAndProgressCanStopIt) {
  TriangleMesh one;
  one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  one.indices = {0, 1, 2};
  for (const auto& t : estimate_vertex_curvature(one)) EXPECT_TRUE(std::isnan(t.xx));
  const TriangleMesh torus = tessellate_torus(1, 0.4, 200, 80);
  double last = 0;
  int reports = 0;
  EXPECT_THROW((void)estimate_vertex_curvature(torus, [&](double f) {
                 EXPECT_GE(f, last) << "never backwards";
                 last = f;
                 ++reports;
                 if (f > 0.2) throw std::runtime_error("stop");
               }),
               std::runtime_error);
  // 16,000 vertices in chunks of 4,096: the first report is past 0.2 and throws; no chunk
  // reports after that.
  EXPECT_EQ(reports, 1);
  EXPECT_LT(last, 0.6);
}

TEST(MeshCurvature, ExactVertexCurvatureIsTheSurfacesAtEachVertex) {
  const TriangleMesh mesh = tessellate_torus(1.0, 0.4, 40, 16);
  const test::TorusBehindTheMesh exact(mesh);
  const auto tensors = exact_vertex_curvature(mesh, 0, exact);
  ASSERT_EQ(tensors.size(), mesh.positions.size());
  const Torus torus(1.0, 0.4);
  int nan = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto c = core::curvature_from_tensor(tensors[v], Vec3(mesh.normals[v]));
    if (!c) {
      ++nan;
      continue;
    }
    const auto want = torus.curvature(Vec3(mesh.positions[v]));
    EXPECT_NEAR(c->k1, want->k1, 1e-5);  // the tensor is single precision: ~1e-7 of 2.5
    EXPECT_NEAR(c->k2, want->k2, 1e-5);
  }
  // Triangle 0 has no surface behind it: its corners take their values from their other
  // triangles, so no vertex is left without one.
  EXPECT_EQ(nan, 0);
  for (const auto& t : exact_vertex_curvature(mesh, 1, exact)) EXPECT_TRUE(std::isnan(t.xx)) << "another mesh: none";
}

}  // namespace
}  // namespace cs::geom
