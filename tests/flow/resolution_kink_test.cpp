// The paper's Fig. 2 as a measurement: a streamline of the resolution-change field crosses
// x = 0, where the grid goes from 8 to 32 cells a unit. Its tangent turns at a different rate
// on either side, so every function of the tangent has a kink (a jump of its derivative
// along the line) there. Cycle shading's s_c shows it strongly; the illuminated-line
// specular term, a slowly varying function of the same angle, shows a far smaller one.
#include <cs/core/illumination.h>
#include <cs/core/presets.h>
#include <cs/core/shading_model.h>
#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

#include <glm/geometric.hpp>

#include "support/reference_model.h"

namespace cs::flow {
namespace {

struct Sample {
  double s;  // arc length
  core::Vec3 point, tangent;
};

// A dense streamline through (-0.4, -0.1, 0): RK4 steps of 1e-4 (about 1e-4 in length).
std::vector<Sample> streamline(const VectorField& field) {
  IntegrationOptions o;
  o.integrator = Integrator::Rk4;
  o.direction = Direction::Forward;
  o.step = 1e-4;
  o.max_steps = 20000;
  o.max_length = 1.0;
  const FieldLine line = trace(field, {-0.4, -0.1, 0}, o);
  std::vector<Sample> out;
  double s = 0;
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    if (i > 0) s += glm::length(line.points[i] - line.points[i - 1]);
    const auto v = field.at(line.points[i], 0);
    if (v) out.push_back({s, line.points[i], glm::normalize(*v)});
  }
  return out;
}

// The slopes at s0 of f(s) from quadratic fits on the `window` of arc length just before
// and just after s0 (a quadratic, so that f's own curvature over the window does not pass
// for a slope: s_c is a Gaussian a degree wide, which the line crosses in about a window).
std::pair<double, double> one_sided_slopes(const std::vector<Sample>& line, const std::function<double(const Sample&)>& f,
                                           double s0, double window) {
  const auto fit = [&](double lo, double hi) {
    // Least squares a + b x + c x^2 with x = s - s0: the normal equations by Cramer's rule.
    double m[3][3] = {}, r[3] = {};
    int n = 0;
    for (const Sample& p : line)
      if (p.s > lo && p.s < hi) {
        const double x = p.s - s0, y = f(p), powers[3] = {1, x, x * x};
        for (int a = 0; a < 3; ++a) {
          r[a] += powers[a] * y;
          for (int b = 0; b < 3; ++b) m[a][b] += powers[a] * powers[b];
        }
        ++n;
      }
    EXPECT_GT(n, 20);
    const auto det = [](const double q[3][3]) {
      return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) - q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
             q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
    };
    double mb[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) mb[a][b] = b == 1 ? r[a] : m[a][b];
    return det(mb) / det(m);
  };
  return {fit(s0 - window, s0), fit(s0, s0 + window)};
}

// Where a line first crosses x = 0: its sample there.
std::optional<Sample> crossing(const std::vector<Sample>& line) {
  for (std::size_t i = 1; i < line.size(); ++i)
    if (line[i - 1].point.x < 0 && line[i].point.x >= 0) return line[i];
  return std::nullopt;
}

// The jump of the tangent's derivative along the line at s0 (after minus before).
Vec3 tangent_kink(const std::vector<Sample>& line, double s0, double window) {
  Vec3 k{0};
  for (int c = 0; c < 3; ++c) {
    const auto [before, after] = one_sided_slopes(line, [c](const Sample& p) { return p.tangent[c]; }, s0, window);
    k[c] = after - before;
  }
  return k;
}

// What the grids predict: trilinear interpolation of the smooth field (linear in y and z,
// so exact across them) is piecewise linear in x, so at the face x = 0 between cells of
// widths h_before and h_after the x-derivative of v jumps by the difference of the two
// cells' secant slopes. Along the line (dt/ds = (I - t t^T) (dv/dx t_x + ...) / |v|) the
// tangent's derivative jumps by that, projected normal to t, times t_x / |v|.
Vec3 predicted_tangent_kink(const Sample& at, const Vec3& v, double h_before, double h_after) {
  const auto secant = [&](double x0, double x1) {
    return (ResolutionChange::smooth({x1, at.point.y, at.point.z}) - ResolutionChange::smooth({x0, at.point.y, at.point.z})) /
           (x1 - x0);
  };
  const Vec3 jump = secant(0, h_after) - secant(-h_before, 0);
  const Vec3 t = glm::normalize(v);
  return (jump - glm::dot(jump, t) * t) * t.x / glm::length(v);
}

TEST(ResolutionKink, TheTangentKinksAtTheResolutionChangeAsTheGridsPredict) {
  const ResolutionChange field;
  const std::vector<Sample> line = streamline(field);
  ASSERT_GT(line.size(), 1000u);
  const auto at = crossing(line);
  ASSERT_TRUE(at) << "the line must cross the resolution change";
  // Quadratic fits over 0.003 of arc length, inside the last coarse and the first fine cell.
  const double window = 0.003;
  const Vec3 kink = tangent_kink(line, at->s, window);
  const Vec3 predicted = predicted_tangent_kink(*at, *field.at(at->point, 0), 1.0 / 8, 1.0 / 32);
  // RK4 steps of 1e-4 across the face smear the jump over one step (1e-4 of the window's
  // 3e-3 on one side): 1% (measured 1e-4 relative).
  EXPECT_LT(glm::length(kink - predicted), 0.01 * glm::length(predicted))
      << "kink (" << kink.x << ", " << kink.y << ", " << kink.z << "), predicted (" << predicted.x << ", "
      << predicted.y << ", " << predicted.z << ")";
  // Where the field is smooth along the line (the middle of a fine cell), no kink: the
  // measurement does not see kinks that are not there (measured 2e-8 of the face's).
  double s_smooth = -1;
  for (const Sample& p : line)
    if (p.point.x > 7.5 / 32 && s_smooth < 0) s_smooth = p.s;
  ASSERT_GT(s_smooth, 0);
  EXPECT_LT(glm::length(tangent_kink(line, s_smooth, window)), 1e-3 * glm::length(predicted));
  // A control field sampled at 1/32 everywhere kinks at x = 0 as its grid predicts too, and
  // by the smaller amount of two fine cells: the kink measures the resolution change.
  struct Smooth final : VectorField {
    std::optional<Vec3> at(const Vec3& p, double) const override { return ResolutionChange::smooth(p); }
    geom::Bounds domain() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
    std::string name() const override { return "smooth"; }
  };
  const GridField fine = GridField::sample(Smooth{}, {{-1, -1, -1}, {1, 1, 1}}, {65, 129, 129});
  const std::vector<Sample> control = streamline(fine);
  const auto control_at = crossing(control);
  ASSERT_TRUE(control_at);
  const Vec3 control_predicted = predicted_tangent_kink(*control_at, *fine.at(control_at->point, 0), 1.0 / 32, 1.0 / 32);
  EXPECT_LT(glm::length(tangent_kink(control, control_at->s, window) - control_predicted),
            0.01 * glm::length(control_predicted));
  EXPECT_GT(glm::length(predicted), 2 * glm::length(control_predicted));
}

TEST(ResolutionKink, CycleShadingShowsTheResolutionChangeFarMoreThanTheHighlight) {
  const ResolutionChange field;
  const std::vector<Sample> line = streamline(field);
  const auto at = crossing(line);
  ASSERT_TRUE(at);
  core::ShadingParams params = *core::preset("default");
  params.pattern = core::Pattern::Cycle;
  const core::ShadingModel model(params, core::Eval::Direct);
  const core::Vec3 light = glm::normalize(core::Vec3{0.3, 0.5, 1}), viewer{0, 0, 1}, up{0, 1, 0};
  const auto point = [&](const Sample& p) { return core::CurvePoint{p.tangent, light, viewer, up}; };
  const auto alpha = [&](const Sample& p) { return model.shade_curve(point(p)).alpha; };
  const auto s_c = [&](const Sample& p) { return model.shade_curve(point(p)).s_c; };
  const auto specular = [&](const Sample& p) {
    const core::ShadingTerms t = model.shade_curve(point(p));
    return core::phong_specular(params.phong, t.n_dot_l, model.curve_arguments(point(p)).r_dot_v);
  };
  const double window = 0.003;
  const auto kink = [&](const std::function<double(const Sample&)>& f) {
    const auto [before, after] = one_sided_slopes(line, f, at->s, window);
    return std::abs(after - before);
  };
  // The tangent's kink (checked above) kinks alpha; any shading that is a function f of
  // alpha kinks by |f'(alpha)| times that, so what the line shows is the slope of the
  // mapping where it crosses: g_c's (a Gaussian a degree wide) against the specular
  // term's (cos^ns, flat away from alpha = 0).
  const double alpha_kink = kink(alpha), a0 = alpha(*at), da = 1e-6;
  ASSERT_GT(alpha_kink, 0.01);
  const auto derivative = [&](const std::function<double(double)>& f) { return std::abs(f(a0 + da) - f(a0 - da)) / (2 * da); };
  const double g_slope = derivative([&](double a) { return test::ref_mapping(params.cycle.g, a); });
  const double spec_slope = derivative([&](double a) { return params.phong.ks * std::pow(std::cos(a), params.phong.ns); });
  // The fits see g_c's curvature over the window (alpha moves by a fifth of the Gaussian's
  // width in it): 20% (measured 11%); the specular term is nearly linear there: 5% (1%).
  EXPECT_NEAR(kink(s_c), g_slope * alpha_kink, 0.2 * g_slope * alpha_kink);
  EXPECT_NEAR(kink(specular), spec_slope * alpha_kink, 0.05 * spec_slope * alpha_kink);
  EXPECT_GT(g_slope, 1000 * spec_slope) << "at alpha = " << a0;
}

}  // namespace
}  // namespace cs::flow
