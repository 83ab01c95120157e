// Field-line integration against closed-form solutions and independent integrations.
#include <cs/flow/analytic_fields.h>
#include <cs/flow/integrate.h>
#include <cs/flow/seeding.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <boost/numeric/odeint.hpp>
#include <glm/geometric.hpp>

namespace cs::flow {
namespace {

// Rigid rotation about z: x(t) = (cos t, sin t, z0) from (1, 0, z0).
class Rotation final : public VectorField {
 public:
  std::optional<Vec3> at(const Vec3& p, double) const override {
    if (glm::length(p) > 10) return std::nullopt;
    return Vec3{-p.y, p.x, 0};
  }
  geom::Bounds domain() const override { return {{-10, -10, -10}, {10, 10, 10}}; }
  std::string name() const override { return "rotation"; }
};

// A constant field in a unit box.
class Uniform final : public VectorField {
 public:
  explicit Uniform(Vec3 v) : v_(v) {}
  std::optional<Vec3> at(const Vec3& p, double) const override {
    if (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1 || p.z < 0 || p.z > 1) return std::nullopt;
    return v_;
  }
  geom::Bounds domain() const override { return {{0, 0, 0}, {1, 1, 1}}; }
  std::string name() const override { return "uniform"; }

 private:
  Vec3 v_;
};

// Error after one revolution (t = 2 pi) with RK4 and a fixed step h.
double rk4_error(double h) {
  IntegrationOptions o;
  o.integrator = Integrator::Rk4;
  o.direction = Direction::Forward;
  o.step = h;
  o.max_steps = static_cast<int>(std::lround(2 * core::kPi / h));
  o.max_length = 1e9;
  const FieldLine line = trace(Rotation(), {1, 0, 0}, o);
  EXPECT_EQ(line.forward_end, Termination::MaxSteps);
  const double t = line.times.back();
  return glm::length(line.points.back() - Vec3{std::cos(t), std::sin(t), 0});
}

TEST(Integrate, Rk4ErrorFallsAsTheFourthPowerOfTheStep) {
  const double e1 = rk4_error(2 * core::kPi / 50), e2 = rk4_error(2 * core::kPi / 100),
               e3 = rk4_error(2 * core::kPi / 200);
  // Global error ~ h^4: halving the step divides it by 16.
  EXPECT_NEAR(e1 / e2, 16.0, 1.5) << e1 << " " << e2;
  EXPECT_NEAR(e2 / e3, 16.0, 1.5) << e2 << " " << e3;
  EXPECT_LT(e3, 1e-6);
}

TEST(Integrate, Rk45MeetsItsToleranceAndTakesFewerStepsWhenLooser) {
  int previous_steps = 1 << 30;
  for (double tol : {1e-10, 1e-8, 1e-6}) {
    IntegrationOptions o;
    o.direction = Direction::Forward;
    o.tolerance = tol;
    o.max_length = 2 * core::kPi;  // one revolution of the unit circle
    const FieldLine line = trace(Rotation(), {1, 0, 0}, o);
    EXPECT_EQ(line.forward_end, Termination::MaxLength);
    // Every point lies on the unit circle within the accumulated local tolerance, the last
    // (cut on the curve, not on its step's chord) included; and the line ends where the arc
    // is 2 pi long, back at the seed.
    double worst = 0;
    for (const Vec3& p : line.points) worst = std::max(worst, std::abs(glm::length(p) - 1.0));
    EXPECT_LT(worst, tol * line.steps + 1e-12) << tol;
    EXPECT_LT(glm::length(line.points.back() - Vec3{1, 0, 0}), 10 * tol * line.steps + 1e-12) << tol;
    EXPECT_LT(line.steps, previous_steps) << tol;
    previous_steps = line.steps;
  }
}

TEST(Integrate, TerminationReasonsAreKept) {
  IntegrationOptions o;
  const FieldLine through = trace(Uniform({1, 0, 0}), {0.5, 0.5, 0.5}, o);
  EXPECT_EQ(through.forward_end, Termination::DomainExit);
  EXPECT_EQ(through.backward_end, Termination::DomainExit);
  EXPECT_NEAR(through.points.front().x, 0.0, 1e-6);  // crept up to both walls
  EXPECT_NEAR(through.points.back().x, 1.0, 1e-6);
  EXPECT_NEAR(through.points[through.seed_index].x, 0.5, 1e-15);
  EXPECT_EQ(trace(Uniform({0, 0, 0}), {0.5, 0.5, 0.5}, o).forward_end, Termination::Stagnation);
  EXPECT_EQ(trace(Uniform({1, 0, 0}), {2, 0.5, 0.5}, o).forward_end, Termination::DomainExit);  // seed outside
  EXPECT_EQ(trace(Uniform({std::nan(""), 0, 0}), {0.5, 0.5, 0.5}, o).forward_end, Termination::Stagnation);
  o.max_length = 0.1;
  const FieldLine short_line = trace(Uniform({0, 1, 0}), {0.5, 0.5, 0.5}, o);
  EXPECT_EQ(short_line.forward_end, Termination::MaxLength);
  EXPECT_NEAR(short_line.points.back().y - 0.5, 0.1, 1e-12);
  o.max_length = 0;
  o.max_steps = 3;
  o.integrator = Integrator::Rk4;
  o.step = 0.01;
  EXPECT_EQ(trace(Uniform({0, 1, 0}), {0.5, 0.5, 0.5}, o).forward_end, Termination::MaxSteps);
}

TEST(Integrate, AbcStreamlineMatchesATightReference) {
  const AbcFlow abc;
  IntegrationOptions o;
  o.direction = Direction::Forward;
  o.max_length = 1.5;
  const FieldLine line = trace(abc, {3, 3, 3}, o);  // default tolerance: 1e-6 of the diagonal
  IntegrationOptions tight = o;
  tight.integrator = Integrator::Rk4;
  tight.step = 1e-4;
  tight.max_steps = 1'000'000;
  const FieldLine reference = trace(abc, {3, 3, 3}, tight);
  ASSERT_EQ(line.forward_end, Termination::MaxLength);
  ASSERT_GT(line.points.size(), 10u);
  // Every RK45 point against the reference at the same time (its points are 1e-4 apart in
  // time, so linear interpolation between them is good to ~1e-8).
  double worst = 0;
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    const double k = line.times[i] / 1e-4;
    const std::size_t j = static_cast<std::size_t>(k);
    ASSERT_LT(j + 1, reference.points.size());
    const Vec3 r = reference.points[j] + (k - static_cast<double>(j)) * (reference.points[j + 1] - reference.points[j]);
    worst = std::max(worst, glm::length(line.points[i] - r));
  }
  EXPECT_LT(worst, 1e-4);
}

// An independent streamline: Boost.Odeint's Runge-Kutta-Fehlberg 7(8) at 1e-12 on
// dx/ds = v / |v|, so the curve is parametrised by arc length and s = `length` is exact.
// Returns the points at every `spacing` of arc length, the last at `length`.
// (GCC sees Boost's default-constructed stepper state as uninitialised when inlining its copy.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
std::vector<Vec3> odeint_streamline(const VectorField& field, const Vec3& seed, double length, double spacing) {
  using State = std::array<double, 3>;
  namespace odeint = boost::numeric::odeint;
  const auto tangent = [&](const State& x, State& dxds, double) {
    const Vec3 v = field.at({x[0], x[1], x[2]}, 0).value_or(Vec3{0});  // the tests stay inside
    const Vec3 t = v / glm::length(v);
    dxds = {t.x, t.y, t.z};
  };
  std::vector<Vec3> points;
  State x{seed.x, seed.y, seed.z};
  const int n = static_cast<int>(std::lround(length / spacing));
  odeint::integrate_n_steps(odeint::make_controlled<odeint::runge_kutta_fehlberg78<State>>(1e-12, 1e-12), tangent, x,
                            0.0, length / n, n,
                            [&](const State& p, double) { points.push_back({p[0], p[1], p[2]}); });
  return points;
}
#pragma GCC diagnostic pop

// The distance of p to a polyline.
double distance_to(const std::vector<Vec3>& polyline, const Vec3& p) {
  double d = INFINITY;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Vec3 a = polyline[i - 1], ab = polyline[i] - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    d = std::min(d, glm::length(a + t * ab - p));
  }
  return d;
}

TEST(Integrate, TheEndPointAtTheLengthLimitLiesOnTheCurve) {
  // A line cut at max_length must end where the curve has that arc length, as accurately
  // as its other points lie on the curve: not on the chord of its last step, nor at the
  // length of the polyline (shorter than the curve's).
  const AbcFlow abc;
  const Vec3 seed{3, 3, 3};
  const double length = 4;
  const std::vector<Vec3> reference = odeint_streamline(abc, seed, length, 1e-3);  // chords ~1e-7 off
  for (const double tolerance : {1e-8, 1e-6}) {
    IntegrationOptions o;
    o.direction = Direction::Forward;
    o.tolerance = tolerance;
    o.max_length = length;
    const FieldLine line = trace(abc, seed, o);
    ASSERT_EQ(line.forward_end, Termination::MaxLength);
    ASSERT_GT(line.points.size(), 10u);
    double worst = 0;
    for (std::size_t i = 1; i + 1 < line.points.size(); ++i)
      worst = std::max(worst, distance_to(reference, line.points[i]));
    const double end_error = glm::length(line.points.back() - reference.back());
    // A fixed bound: the other points lie within 1.3e-7 of the curve at both tolerances
    // (the reference polyline's chords are ~1e-7 off), the end within 4e-8; 1e-6 is ten
    // times the first, and 300 times below the 3e-4 of an end on its last step's chord.
    EXPECT_LT(worst, 1e-6) << "tolerance " << tolerance;
    EXPECT_LT(end_error, 1e-6) << "tolerance " << tolerance << ": other points within " << worst;
  }
}

// The double gyre's closed form, written out here, integrated with a plain RK4.
Vec3 gyre(const Vec3& p, double t) {
  const double pi = std::acos(-1.0), eps = 0.25, a = 0.1, omega = 2 * pi / 10;
  const double s = eps * std::sin(omega * t), f = s * p.x * p.x + (1 - 2 * s) * p.x, df = 2 * s * p.x + 1 - 2 * s;
  return {-pi * a * std::sin(pi * f) * std::cos(pi * p.y), pi * a * std::cos(pi * f) * std::sin(pi * p.y) * df, 0};
}

TEST(Integrate, DoubleGyrePathlineMatchesAnIndependentIntegration) {
  IntegrationOptions o;
  o.pathline = true;
  o.direction = Direction::Forward;
  o.t0 = 0;
  o.t_end = 10;
  o.tolerance = 1e-9;
  const FieldLine line = trace(DoubleGyre(), {0.3, 0.4, 0}, o);
  ASSERT_EQ(line.forward_end, Termination::TimeEnd);
  EXPECT_NEAR(line.times.back(), 10.0, 1e-12);
  Vec3 x{0.3, 0.4, 0};
  const double h = 1e-3;
  for (double t = 0; t < 10 - 1e-9; t += h) {
    const Vec3 k1 = gyre(x, t), k2 = gyre(x + 0.5 * h * k1, t + 0.5 * h), k3 = gyre(x + 0.5 * h * k2, t + 0.5 * h),
               k4 = gyre(x + h * k3, t + h);
    x += h / 6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT(glm::length(line.points.back() - x), 1e-6);
  // A streamline of the frozen field differs from the pathline: time matters here.
  o.pathline = false;
  o.max_length = line.length();
  EXPECT_GT(glm::length(trace(DoubleGyre(), {0.3, 0.4, 0}, o).points.back() - x), 1e-3);
}

TEST(Integrate, BackwardThenForwardAroundTheSeed) {
  IntegrationOptions o;
  o.max_length = 1.0;
  const FieldLine line = trace(Rotation(), {1, 0, 0}, o);
  EXPECT_EQ(line.backward_end, Termination::MaxLength);
  EXPECT_EQ(line.forward_end, Termination::MaxLength);
  EXPECT_GT(line.seed_index, 0u);
  EXPECT_LT(line.points.front().y, 0);  // backward runs clockwise
  EXPECT_GT(line.points.back().y, 0);
  // Each half is an arc of length 1 of the unit circle.
  EXPECT_LT(glm::length(line.points.front() - Vec3{std::cos(1.0), -std::sin(1.0), 0}), 1e-4);
  EXPECT_LT(glm::length(line.points.back() - Vec3{std::cos(1.0), std::sin(1.0), 0}), 1e-4);
  for (std::size_t i = 1; i < line.times.size(); ++i) EXPECT_GT(line.times[i], line.times[i - 1]);
}

// Every point's velocity is the field there (at the point's time for pathlines): the tracer
// records its own evaluations, so they are exact, also at the length limit's cut, at the
// domain's edge, at a seed without a field (zero) and for the particles of a streakline.
TEST(Integrate, EveryPointCarriesTheFieldsVelocity) {
  const auto expect_field = [](const FieldLine& l, const VectorField& f, bool pathline, double t, const char* what) {
    ASSERT_EQ(l.velocities.size(), l.points.size()) << what;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const auto v = f.at(l.points[i], pathline ? l.times[i] : t);
      ASSERT_TRUE(v) << what << " point " << i;
      EXPECT_LT(glm::length(l.velocities[i] - *v), 1e-14 * (1 + glm::length(*v))) << what << " point " << i;
    }
  };
  IntegrationOptions o;
  o.max_length = 1.0;
  expect_field(trace(Rotation(), {1, 0, 0.5}, o), Rotation(), false, 0, "rk45, both ways, cut at the length");
  o.integrator = Integrator::Rk4;
  o.step = 0.01;
  expect_field(trace(Rotation(), {1, 0, 0.5}, o), Rotation(), false, 0, "rk4");
  o = IntegrationOptions{};
  const Uniform uniform({0.3, 1, 0});
  expect_field(trace(uniform, {0.5, 0.5, 0.5}, o), uniform, false, 0, "crept up to the domain's edge");
  const FieldLine outside = trace(uniform, {2, 0.5, 0.5}, o);
  ASSERT_EQ(outside.velocities.size(), 1u);
  EXPECT_EQ(outside.velocities[0], Vec3{0});
  o.pathline = true;
  o.direction = Direction::Forward;
  o.t_end = 3;
  expect_field(trace(DoubleGyre(), {0.3, 0.4, 0}, o), DoubleGyre(), true, 0, "double-gyre pathline");
  o.t_end = 2;
  const auto streak = streaklines(DoubleGyre(), {{1.2, 0.3, 0}}, o, 5);
  ASSERT_EQ(streak[0].points.size(), 5u);
  expect_field(streak[0], DoubleGyre(), false, 2, "streakline particles at t_end");
}

TEST(Integrate, ParallelTracingIsDeterministic) {
  const AbcFlow abc;
  const auto seeds = random_in_box(abc.domain(), 200, 7);
  IntegrationOptions o;
  o.max_length = 2;
  const auto lines = trace_all(abc, seeds, o);
  ASSERT_EQ(lines.size(), seeds.size());
  for (std::size_t i = 0; i < seeds.size(); i += 37) {
    const FieldLine one = trace(abc, seeds[i], o);
    EXPECT_EQ(one.points, lines[i].points) << i;
  }
  EXPECT_EQ(random_in_box(abc.domain(), 5, 7), random_in_box(abc.domain(), 5, 7));
  EXPECT_NE(random_in_box(abc.domain(), 5, 7), random_in_box(abc.domain(), 5, 8));
}

TEST(Integrate, BadOptionsAreNamed) {
  IntegrationOptions o;
  o.step = -1;
  EXPECT_NE(validate(o).find("step"), std::string::npos);
  o = {};
  o.max_steps = 0;
  EXPECT_NE(validate(o).find("max steps"), std::string::npos);
  o = {};
  o.pathline = true;
  o.t_end = o.t0;
  EXPECT_NE(validate(o).find("end time"), std::string::npos);
  EXPECT_EQ(validate(IntegrationOptions{}), "");
}

TEST(Fields, GridSamplesInterpolateTrilinearlyAndMasksEndLines) {
  // A linear field is reproduced exactly by trilinear interpolation.
  class Linear final : public VectorField {
   public:
    std::optional<Vec3> at(const Vec3& p, double) const override { return Vec3{p.y + 2 * p.z, -p.x, 0.5 * p.x + 1}; }
    geom::Bounds domain() const override { return {{0, 0, 0}, {1, 2, 3}}; }
    std::string name() const override { return "linear"; }
  };
  const Linear linear;
  const GridField grid = GridField::sample(linear, linear.domain(), {3, 4, 5});
  for (const Vec3& p : random_in_box(linear.domain(), 50, 3)) {
    const auto v = grid.at(p, 0);
    ASSERT_TRUE(v);
    EXPECT_LT(glm::length(*v - *linear.at(p, 0)), 1e-12);
  }
  EXPECT_FALSE(grid.at({1.5, 0, 0}, 0));
  std::vector<Vec3> values(8, Vec3{1, 0, 0});
  std::vector<unsigned char> mask(8, 1);
  mask[7] = 0;
  EXPECT_FALSE(GridField({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, values, mask).at({0.5, 0.5, 0.5}, 0));
  // A line into masked cells ends "masked", one out of the grid "domain-exit".
  std::vector<Vec3> flow_x(27, Vec3{1, 0, 0});
  std::vector<unsigned char> wall(27, 1);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) wall[static_cast<std::size_t>((k * 3 + j) * 3 + 2)] = 0;  // the x = 2 plane
  const GridField walled({0, 0, 0}, {1, 1, 1}, {3, 3, 3}, flow_x, wall);
  const FieldLine into_wall = trace(walled, {0.2, 1, 1}, IntegrationOptions{});
  EXPECT_EQ(into_wall.forward_end, Termination::Masked);
  EXPECT_NEAR(into_wall.points.back().x, 1.0, 1e-6);  // the first cell with a masked corner
  EXPECT_EQ(into_wall.backward_end, Termination::DomainExit);
  EXPECT_THROW(GridField({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, std::vector<Vec3>(7)), std::invalid_argument);
}

TEST(Fields, BuiltinsAreNamedAndDefinedInTheirDomains) {
  for (const std::string& name : builtin_field_names()) {
    const auto f = builtin_field(name);
    ASSERT_TRUE(f) << name;
    EXPECT_EQ(f->name(), name);
    EXPECT_TRUE(f->at(f->domain().centre(), 0)) << name;
    EXPECT_FALSE(f->at(f->domain().hi + Vec3{1, 1, 1}, 0)) << name;
  }
  EXPECT_FALSE(builtin_field("zebra"));
  // ABC is a Beltrami field: curl v = v. Checked by central differences.
  const AbcFlow abc;
  const Vec3 p{1.1, 2.2, 3.3};
  const double e = 1e-5;
  const auto d = [&](int axis) {
    Vec3 q = p, r = p;
    q[axis] += e;
    r[axis] -= e;
    return (*abc.at(q, 0) - *abc.at(r, 0)) / (2 * e);
  };
  const Vec3 dx = d(0), dy = d(1), dz = d(2);
  const Vec3 curl{dy.z - dz.y, dz.x - dx.z, dx.y - dy.x};
  EXPECT_LT(glm::length(curl - *abc.at(p, 0)), 1e-8);
  // The resolution-change field agrees with its smooth original at the grid points of
  // either side and differs between them.
  const ResolutionChange rc;
  EXPECT_LT(glm::length(*rc.at({-0.5, 0.25, 0.5}, 0) - ResolutionChange::smooth({-0.5, 0.25, 0.5})), 1e-12);
  EXPECT_LT(glm::length(*rc.at({0.5, 0.25, 0.5}, 0) - ResolutionChange::smooth({0.5, 0.25, 0.5})), 1e-12);
}

}  // namespace
}  // namespace cs::flow

namespace cs::flow {
namespace {

TEST(Streaklines, InAUniformFieldParticlesLineUpBehindTheSeed) {
  class Drift final : public VectorField {
   public:
    std::optional<Vec3> at(const Vec3& p, double) const override {
      if (p.x < 0 || p.x > 10 || std::abs(p.y) > 1 || std::abs(p.z) > 1) return std::nullopt;
      return Vec3{2, 0, 0};
    }
    geom::Bounds domain() const override { return {{0, -1, -1}, {10, 1, 1}}; }
    std::string name() const override { return "drift"; }
  };
  IntegrationOptions o;
  o.t0 = 0;
  o.t_end = 1;
  const auto lines = streaklines(Drift(), {{1, 0, 0}}, o, 11);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].points.size(), 11u);
  // Released at t_k = k / 10, at t = 1 a particle is 2 (1 - t_k) downstream of the seed.
  for (std::size_t j = 0; j < 11; ++j) {
    const double release = lines[0].times[j];
    EXPECT_NEAR(lines[0].points[j].x, 1 + 2 * (1 - release), 1e-9) << j;
  }
  EXPECT_NEAR(lines[0].points.front().x, 1.0, 1e-12);  // the newest is at the seed
}

TEST(Streaklines, InASteadyFieldTheyLieOnTheStreamline) {
  // The classic identity: for a steady field streaklines, pathlines and streamlines agree.
  const AbcFlow abc;
  IntegrationOptions o;
  o.t0 = 0;
  o.t_end = 1;
  o.tolerance = 1e-10;
  const auto streak = streaklines(abc, {{3, 3, 3}}, o, 6);
  IntegrationOptions s;
  s.direction = Direction::Forward;
  s.tolerance = 1e-10;
  s.max_segment = 1e-3;
  s.max_steps = 1'000'000;
  s.max_length = 10;
  const FieldLine stream = trace(abc, {3, 3, 3}, s);
  for (const Vec3& p : streak[0].points) {
    double nearest = 1e9;
    for (const Vec3& q : stream.points) nearest = std::min(nearest, glm::length(p - q));
    EXPECT_LT(nearest, 1e-3) << p.x << "," << p.y << "," << p.z;  // within the streamline's point spacing
  }
  // In the unsteady double gyre they do not: the streakline leaves the frozen streamline.
  const DoubleGyre gyre;
  IntegrationOptions g = o;
  g.t_end = 8;
  const auto gs = streaklines(gyre, {{1.2, 0.3, 0}}, g, 20);
  IntegrationOptions frozen = s;
  frozen.t0 = 8;
  const FieldLine fs = trace(gyre, {1.2, 0.3, 0}, frozen);
  double worst = 0;
  for (const Vec3& p : gs[0].points) {
    double nearest = 1e9;
    for (const Vec3& q : fs.points) nearest = std::min(nearest, glm::length(p - q));
    worst = std::max(worst, nearest);
  }
  EXPECT_GT(worst, 0.01);
  EXPECT_THROW((void)streaklines(gyre, {{1, 0.5, 0}}, g, 1), std::invalid_argument);
}

}  // namespace
}  // namespace cs::flow

#include <cs/flow/even_seeding.h>

namespace cs::flow {
namespace {

TEST(EvenSpacing, LinesKeepTheirDistanceAndFillTheDomain) {
  // A swirl in the unit cube that also converges on its axis: lines wind around z and
  // crowd as they go, so they must be cut to stay the test distance apart; and every part
  // of the domain must still have a line near it.
  class Swirl final : public VectorField {
   public:
    std::optional<Vec3> at(const Vec3& p, double) const override {
      if (p.x < 0 || p.x > 1 || p.y < 0 || p.y > 1 || p.z < 0 || p.z > 1) return std::nullopt;
      return Vec3{-(p.y - 0.5) - 0.8 * (p.x - 0.5), p.x - 0.5 - 0.8 * (p.y - 0.5), 0.3};
    }
    geom::Bounds domain() const override { return {{0, 0, 0}, {1, 1, 1}}; }
    std::string name() const override { return "swirl"; }
  };
  const Swirl swirl;
  EvenSpacing e;
  e.separation = 0.2;
  IntegrationOptions o;
  o.max_length = 3;
  const auto lines = evenly_spaced_lines(swirl, o, e);
  ASSERT_GT(lines.size(), 5u);
  double closest = 1e9;
  for (std::size_t a = 0; a < lines.size(); ++a)
    for (std::size_t b = a + 1; b < lines.size(); ++b)
      for (const Vec3& p : lines[a].points)
        for (const Vec3& q : lines[b].points) closest = std::min(closest, glm::length(p - q));
  EXPECT_GE(closest, 0.5 * e.separation - 1e-9);
  int far = 0;
  const auto probes = random_in_box(swirl.domain(), 400, 99);
  for (const Vec3& p : probes) {
    double d = 1e9;
    for (const auto& l : lines)
      for (const Vec3& q : l.points) d = std::min(d, glm::length(p - q));
    far += d > 1.5 * e.separation;
  }
  EXPECT_LT(far, 8) << far << " of 400 probes far from every line";
  // The same lines every time.
  const auto again = evenly_spaced_lines(swirl, o, e);
  ASSERT_EQ(again.size(), lines.size());
  EXPECT_EQ(again.back().points, lines.back().points);
  // Lines cut short keep each point's velocity with the point.
  for (const auto& l : lines) {
    ASSERT_EQ(l.velocities.size(), l.points.size());
    for (std::size_t i = 0; i < l.points.size(); ++i) EXPECT_EQ(l.velocities[i], *swirl.at(l.points[i], 0));
  }
  e.test_ratio = 0;
  EXPECT_THROW((void)evenly_spaced_lines(swirl, o, e), std::invalid_argument);
}

}  // namespace
}  // namespace cs::flow
