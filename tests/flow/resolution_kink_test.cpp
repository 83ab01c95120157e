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

#include <glm/geometric.hpp>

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

// The slopes of f(s) fitted on the `window` of arc length just before and just after s0.
std::pair<double, double> one_sided_slopes(const std::vector<Sample>& line, const std::function<double(const Sample&)>& f,
                                           double s0, double window) {
  const auto fit = [&](double lo, double hi) {
    double n = 0, ms = 0, mf = 0, sss = 0, ssf = 0;
    for (const Sample& p : line)
      if (p.s > lo && p.s < hi) {
        const double y = f(p);
        n += 1;
        ms += p.s;
        mf += y;
        sss += p.s * p.s;
        ssf += p.s * y;
      }
    EXPECT_GT(n, 20);
    return (ssf - ms * mf / n) / (sss - ms * ms / n);
  };
  return {fit(s0 - window, s0 - 0.1 * window), fit(s0 + 0.1 * window, s0 + window)};
}

TEST(ResolutionKink, CycleShadingShowsTheResolutionChangeFarMoreThanTheHighlight) {
  const ResolutionChange field;
  const std::vector<Sample> line = streamline(field);
  ASSERT_GT(line.size(), 1000u);
  // Where the line crosses x = 0.
  double s_cross = -1;
  for (std::size_t i = 1; i < line.size(); ++i)
    if (line[i - 1].point.x < 0 && line[i].point.x >= 0) s_cross = line[i].s;
  ASSERT_GT(s_cross, 0) << "the line must cross the resolution change";

  core::ShadingParams params = *core::preset("default");
  params.pattern = core::Pattern::Cycle;
  const core::ShadingModel model(params, core::Eval::Direct);
  const core::Vec3 light = glm::normalize(core::Vec3{0.3, 0.5, 1}), viewer{0, 0, 1}, up{0, 1, 0};
  const auto point = [&](const Sample& p) { return core::CurvePoint{p.tangent, light, viewer, up}; };
  const auto s_c = [&](const Sample& p) { return model.shade_curve(point(p)).s_c; };
  const auto specular = [&](const Sample& p) {
    const core::ShadingTerms t = model.shade_curve(point(p));
    return core::phong_specular(params.phong, t.n_dot_l, model.curve_arguments(point(p)).r_dot_v);
  };
  const auto alpha = [&](const Sample& p) { return model.shade_curve(point(p)).alpha; };

  // Windows inside one coarse cell (1/8) before and one fine cell (1/32) after the plane.
  const double window = 0.012;
  const auto kink = [&](const std::function<double(const Sample&)>& f, double s0) {
    const auto [before, after] = one_sided_slopes(line, f, s0, window);
    return std::abs(after - before);
  };
  // The tangent's angle kinks at the plane, by more than at the same place of a control
  // field sampled finely everywhere (a fine cell face: a jump a quarter the size, in theory
  // (h_fine + h_coarse) / 2 against h_fine = 2.5x, plus the measure's own curvature term).
  const double alpha_kink = kink(alpha, s_cross);
  struct Smooth final : VectorField {
    std::optional<Vec3> at(const Vec3& p, double) const override { return ResolutionChange::smooth(p); }
    geom::Bounds domain() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
    std::string name() const override { return "smooth"; }
  };
  const GridField fine = GridField::sample(Smooth{}, {{-1, -1, -1}, {1, 1, 1}}, {65, 129, 129});
  const std::vector<Sample> control = streamline(fine);
  double s_control = -1;
  for (std::size_t i = 1; i < control.size(); ++i)
    if (control[i - 1].point.x < 0 && control[i].point.x >= 0) s_control = control[i].s;
  const auto control_alpha = [&](double s0) {
    const auto [before, after] = one_sided_slopes(control, alpha, s0, window);
    return std::abs(after - before);
  };
  EXPECT_GT(alpha_kink, 1.5 * control_alpha(s_control)) << "the turning rate jumps where the resolution changes";
  // ... and not in the middle of a fine cell, where the field is smooth: the measurement
  // does not see kinks that are not there.
  double s_smooth = -1;
  for (const Sample& p : line)
    if (p.point.x > 7.5 / 32 && s_smooth < 0) s_smooth = p.s;  // the middle of a fine cell along x
  ASSERT_GT(s_smooth, 0);
  EXPECT_LT(kink(alpha, s_smooth), 0.25 * alpha_kink);

  // The same kink through the two shadings: s_c by far the stronger.
  const double sc_kink = kink(s_c, s_cross), spec_kink = kink(specular, s_cross);
  EXPECT_GT(sc_kink, 5 * spec_kink) << "s_c kink " << sc_kink << ", specular kink " << spec_kink;
  EXPECT_GT(sc_kink, 0.1) << "a visible change of the stripes' spacing (s_c per unit length)";
}

}  // namespace
}  // namespace cs::flow
