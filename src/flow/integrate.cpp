#include "cs/flow/integrate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cs::flow {

std::string to_string(Termination t) {
  switch (t) {
    case Termination::DomainExit: return "domain-exit";
    case Termination::Masked: return "masked";
    case Termination::MaxLength: return "max-length";
    case Termination::MaxSteps: return "max-steps";
    case Termination::Stagnation: return "stagnation";
    case Termination::StepTooSmall: return "step-too-small";
    case Termination::TimeEnd: return "time-end";
  }
  return "?";
}

std::string validate(const IntegrationOptions& o) {
  const auto bad = [](double v) { return !(v >= 0) || !std::isfinite(v); };
  if (bad(o.step)) return "step must be positive";
  if (bad(o.tolerance)) return "tolerance must be positive";
  if (bad(o.min_step) || bad(o.max_step)) return "min/max step must be positive";
  if (o.max_step > 0 && o.min_step > o.max_step) return "min step exceeds max step";
  if (bad(o.max_length)) return "max length must be positive";
  if (bad(o.max_segment)) return "max segment must be positive";
  if (o.max_steps < 1 || o.max_steps > 100'000'000) return "max steps must be between 1 and 1e8";
  if (bad(o.stagnation_speed)) return "stagnation speed must be zero or positive";
  if (!std::isfinite(o.t0) || !std::isfinite(o.t_end)) return "times must be finite";
  if (o.pathline && o.t_end <= o.t0) return "pathlines need an end time after the start time";
  return "";
}

double FieldLine::length() const {
  double l = 0;
  for (std::size_t i = 1; i < points.size(); ++i) l += glm::length(points[i] - points[i - 1]);
  return l;
}

namespace {

// The field as the ODE dx/dtau = sign v(x, t0 + sign tau), tau >= 0 the integration time
// (a streamline keeps the field at t0).
struct Ode {
  const VectorField& field;
  const IntegrationOptions& o;
  double sign;
  std::optional<Vec3> operator()(const Vec3& x, double tau) const {
    const auto v = field.at(x, o.pathline ? o.t0 + sign * tau : o.t0);
    if (!v) return std::nullopt;
    return sign * *v;
  }
};

// One step from x over h: its end, the error estimate (RK45) and the stage derivatives,
// which give the curve between the two ends (dense output) without further field lookups.
struct Step {
  std::optional<Vec3> x;  // the end; nullopt: a stage, or the end, left the field
  double error = 0;
  Vec3 x0{0};
  double h = 0;
  Integrator method = Integrator::Rk45;
  std::array<Vec3, 7> k{};  // RK45: Dormand-Prince's k1..k7 (k7: at the end); RK4: k1 and, in k[6], the end's
  [[nodiscard]] const Vec3& end_rate() const { return k[6]; }
};

// RK4 with the derivative at the start known (the previous step's end: one lookup fewer);
// the end's derivative is looked up for the dense output and becomes the next step's k1.
Step rk4(const Ode& f, const Vec3& x, const Vec3& k1, double s, double h) {
  Step out{.x = std::nullopt, .error = 0, .x0 = x, .h = h, .method = Integrator::Rk4, .k = {}};
  const auto k2 = f(x + 0.5 * h * k1, s + 0.5 * h);
  if (!k2) return out;
  const auto k3 = f(x + 0.5 * h * *k2, s + 0.5 * h);
  if (!k3) return out;
  const auto k4 = f(x + h * *k3, s + h);
  if (!k4) return out;
  const Vec3 y = x + h / 6.0 * (k1 + 2.0 * *k2 + 2.0 * *k3 + *k4);
  const auto k_end = f(y, s + h);
  if (!k_end) return out;
  out.k[0] = k1;
  out.k[6] = *k_end;
  out.x = y;
  return out;
}

// Dormand-Prince 5(4): the fifth-order solution and the size of its difference to the
// fourth. First same as last: k7 is the derivative at the end, the next step's k1.
Step rk45(const Ode& f, const Vec3& x, const Vec3& k1, double s, double h) {
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  Step out{.x = std::nullopt, .error = 0, .x0 = x, .h = h, .method = Integrator::Rk45, .k = {}};
  const auto k2 = f(x + h * a21 * k1, s + c2 * h);
  if (!k2) return out;
  const auto k3 = f(x + h * (a31 * k1 + a32 * *k2), s + c3 * h);
  if (!k3) return out;
  const auto k4 = f(x + h * (a41 * k1 + a42 * *k2 + a43 * *k3), s + c4 * h);
  if (!k4) return out;
  const auto k5 = f(x + h * (a51 * k1 + a52 * *k2 + a53 * *k3 + a54 * *k4), s + c5 * h);
  if (!k5) return out;
  const auto k6 = f(x + h * (a61 * k1 + a62 * *k2 + a63 * *k3 + a64 * *k4 + a65 * *k5), s + h);
  if (!k6) return out;
  const Vec3 y = x + h * (b1 * k1 + b3 * *k3 + b4 * *k4 + b5 * *k5 + b6 * *k6);
  const auto k7 = f(y, s + h);
  if (!k7) return out;
  out.k = {k1, *k2, *k3, *k4, *k5, *k6, *k7};
  out.error = h * glm::length(e1 * k1 + e3 * *k3 + e4 * *k4 + e5 * *k5 + e6 * *k6 + e7 * *k7);
  out.x = y;
  return out;
}

// Dormand and Prince's fourth-order continuous extension (Hairer, Norsett and Wanner,
// "Solving ODEs I", II.6): x(x0 + theta h) = x0 + h sum_i k_i sum_j P[i][j] theta^(j+1).
constexpr std::array<std::array<double, 4>, 7> kDenseRk45{{
    {1.0, -8048581381.0 / 2820520608, 8663915743.0 / 2820520608, -12715105075.0 / 11282082432},
    {0.0, 0.0, 0.0, 0.0},
    {0.0, 131558114200.0 / 32700410799, -68118460800.0 / 10900136933, 87487479700.0 / 32700410799},
    {0.0, -1754552775.0 / 470086768, 14199869525.0 / 1410260304, -10690763975.0 / 1880347072},
    {0.0, 127303824393.0 / 49829197408, -318862633887.0 / 49829197408, 701980252875.0 / 199316789632},
    {0.0, -282668133.0 / 205662961, 2019193451.0 / 616988883, -1453857185.0 / 822651844},
    {0.0, 40617522.0 / 29380423, -110615467.0 / 29380423, 69997945.0 / 29380423},
}};

// The curve within an accepted step at the fraction theta of it (0: its start, 1: its end).
// RK4 has no continuous extension of its own: the cubic Hermite through both ends.
Vec3 point_in(const Step& s, double theta) {
  const double t = theta, t2 = t * t, t3 = t2 * t;
  if (s.method == Integrator::Rk4)
    return (2 * t3 - 3 * t2 + 1) * s.x0 + (t3 - 2 * t2 + t) * s.h * s.k[0] + (3 * t2 - 2 * t3) * *s.x +
           (t3 - t2) * s.h * s.end_rate();
  Vec3 sum{0};
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& p = kDenseRk45[i];
    sum += (p[0] * t + p[1] * t2 + p[2] * t3 + p[3] * t2 * t2) * s.k[i];
  }
  return s.x0 + s.h * sum;
}

// The curve's derivative (dx/dtau) within an accepted step at the fraction theta.
Vec3 rate_in(const Step& s, double theta) {
  const double t = theta, t2 = t * t, t3 = t2 * t;
  if (s.method == Integrator::Rk4)
    return ((6 * t2 - 6 * t) * (s.x0 - *s.x)) / s.h + (3 * t2 - 4 * t + 1) * s.k[0] + (3 * t2 - 2 * t) * s.end_rate();
  Vec3 sum{0};
  for (std::size_t i = 0; i < 7; ++i) {
    const auto& p = kDenseRk45[i];
    sum += (p[0] + 2 * p[1] * t + 3 * p[2] * t2 + 4 * p[3] * t3) * s.k[i];
  }
  return sum;
}

// The curve's arc length over the first fraction theta of a step, by Simpson's rule on its
// speed. A line's length is booked in arc length, not as the sum of its chords, which is
// shorter by ~h^2 kappa^2 / 24 a unit length: a line cut at max_length ends where the
// curve, not its polygon, is that long.
double arc_length_in(const Step& s, double theta) {
  const double speed0 = glm::length(s.k[0]), speed_mid = glm::length(rate_in(s, 0.5 * theta)),
               speed1 = theta == 1.0 ? glm::length(s.end_rate()) : glm::length(rate_in(s, theta));
  return std::abs(s.h) * theta / 6 * (speed0 + 4 * speed_mid + speed1);
}

// The fraction of a step at which the curve has the arc length `wanted` (< the step's
// `full` length), by Newton's method on arc_length_in.
double fraction_at_length(const Step& s, double wanted, double full) {
  double theta = wanted / full;
  for (int i = 0; i < 8; ++i) {
    const double speed = std::abs(s.h) * glm::length(rate_in(s, theta));
    if (!(speed > 0)) break;
    const double next = std::clamp(theta - (arc_length_in(s, theta) - wanted) / speed, 0.0, 1.0);
    const bool done = std::abs(next - theta) < 1e-13;
    theta = next;
    if (done) break;
  }
  return theta;
}

struct HalfLine {
  std::vector<Vec3> points;
  std::vector<double> times;
  std::vector<Vec3> velocities;  // the field's, v(x, t): not the ODE's sign * v
  Termination end = Termination::MaxSteps;
  int steps = 0;
};

// Where a line that could go no further stopped: on the domain's boundary, or inside it
// (a masked or undefined region).
Termination stop_at(const VectorField& field, const Vec3& x, double diagonal) {
  const geom::Bounds b = field.domain();
  const double inside = std::min({x.x - b.lo.x, b.hi.x - x.x, x.y - b.lo.y, b.hi.y - x.y, x.z - b.lo.z, b.hi.z - x.z});
  return inside > 1e-6 * diagonal ? Termination::Masked : Termination::DomainExit;
}

HalfLine integrate(const VectorField& field, const Vec3& seed, const IntegrationOptions& o, double sign) {
  HalfLine out;
  const double diagonal = 2 * field.domain().radius();
  const Ode f{field, o, sign};
  double tau = 0;
  Vec3 x = seed;
  // `rate`: dx/dtau there, which is sign * v.
  const auto record = [&](const Vec3& rate) {
    out.points.push_back(x);
    out.times.push_back(o.t0 + sign * tau);
    out.velocities.push_back(sign * rate);
  };
  const auto v0 = f(x, tau);
  record(v0 ? *v0 : Vec3{0});
  if (!v0) {
    out.end = stop_at(field, x, diagonal);
    return out;
  }
  const double speed0 = glm::length(*v0);
  if (!(speed0 > o.stagnation_speed)) {
    out.end = Termination::Stagnation;
    return out;
  }
  double h = o.step > 0 ? o.step : diagonal / 200 / speed0;
  const double tol = o.tolerance > 0 ? o.tolerance : 1e-6 * diagonal;
  const double h_min = o.min_step > 0 ? o.min_step : 1e-9 * h;
  const double h_max = o.max_step > 0 ? o.max_step : INFINITY;
  const double max_length = o.max_length > 0 ? o.max_length : 4 * diagonal;
  const double max_segment = o.max_segment > 0 ? o.max_segment : diagonal / 100;
  const double tau_end = o.t_end - o.t0;  // pathlines only
  const bool adaptive = o.integrator == Integrator::Rk45;
  double length = 0;  // of the curve (arc length), not of the polygon
  Vec3 rate = *v0;     // dx/dtau at x: the next step's first stage
  // Once a stage has left the domain the line creeps up to the edge with halved steps that
  // never grow again, and ends when a step would move it less than this.
  bool at_edge = false;
  const double edge_distance = 1e-9 * diagonal;
  while (true) {
    if (out.steps >= o.max_steps) {
      out.end = Termination::MaxSteps;
      return out;
    }
    double step = std::min(h, h_max);
    bool last_in_time = false;
    if (o.pathline && tau + step >= tau_end) {
      step = tau_end - tau;
      last_in_time = true;
    }
    const Step r = adaptive ? rk45(f, x, rate, tau, step) : rk4(f, x, rate, tau, step);
    if (!r.x) {  // a stage left the domain: creep up to its edge, then stop
      at_edge = true;
      h = 0.5 * step;
      if (h * speed0 < edge_distance || h < 1e-300) {
        out.end = stop_at(field, x, diagonal);
        return out;
      }
      continue;
    }
    if (adaptive && r.error > tol) {
      h = step * std::max(0.2, 0.9 * std::pow(tol / r.error, 0.2));
      if (h < h_min) {
        out.end = Termination::StepTooSmall;
        return out;
      }
      continue;
    }
    const double advance = glm::length(*r.x - x);
    if (adaptive && advance > max_segment) {  // too long a segment to draw: a shorter step
      h = 0.9 * step * max_segment / advance;
      continue;
    }
    const double arc = arc_length_in(r, 1.0);
    if (length + arc > max_length) {
      // The last step, cut where the curve (its dense output), not the step's chord, reaches
      // the length limit.
      const double part = fraction_at_length(r, max_length - length, arc);
      x = point_in(r, part);
      tau += part * step;
      // The field there; the step's own curve only if a lookup on it fails (it stays in cells
      // the stages saw, so it should not).
      const auto v = f(x, tau);
      record(v ? *v : rate_in(r, part));
      ++out.steps;
      out.end = Termination::MaxLength;
      return out;
    }
    x = *r.x;
    rate = r.end_rate();
    tau += step;
    length += arc;
    ++out.steps;
    // Creeping up to the domain's edge: move the end point instead of adding ones a hair apart.
    if (at_edge && out.points.size() > 1 && advance < 1e-3 * max_segment) {
      out.points.back() = x;
      out.times.back() = o.t0 + sign * tau;
      out.velocities.back() = sign * rate;
    } else {
      record(rate);
    }
    if (last_in_time) {
      out.end = Termination::TimeEnd;
      return out;
    }
    if (adaptive && !at_edge)
      h = r.error > 0 ? std::clamp(step * 0.9 * std::pow(tol / r.error, 0.2), 0.2 * step, 5.0 * step) : 5.0 * step;
    if (!(glm::length(rate) > o.stagnation_speed)) {
      out.end = Termination::Stagnation;
      return out;
    }
  }
}

}  // namespace

FieldLine trace(const VectorField& field, const Vec3& seed, const IntegrationOptions& o) {
  FieldLine line;
  line.direction = o.direction;
  HalfLine backward, forward;
  if (o.direction != Direction::Forward) backward = integrate(field, seed, o, -1.0);
  if (o.direction != Direction::Backward) forward = integrate(field, seed, o, +1.0);
  if (o.direction == Direction::Forward) {
    line.points = std::move(forward.points);
    line.times = std::move(forward.times);
    line.velocities = std::move(forward.velocities);
    line.forward_end = forward.end;
    line.steps = forward.steps;
    return line;
  }
  // Backward half reversed, then the forward half without its seed.
  line.points.assign(backward.points.rbegin(), backward.points.rend());
  line.times.assign(backward.times.rbegin(), backward.times.rend());
  line.velocities.assign(backward.velocities.rbegin(), backward.velocities.rend());
  line.seed_index = line.points.size() - 1;
  line.backward_end = backward.end;
  line.steps = backward.steps;
  if (o.direction == Direction::Both) {
    line.points.insert(line.points.end(), forward.points.begin() + 1, forward.points.end());
    line.times.insert(line.times.end(), forward.times.begin() + 1, forward.times.end());
    line.velocities.insert(line.velocities.end(), forward.velocities.begin() + 1, forward.velocities.end());
    line.forward_end = forward.end;
    line.steps += forward.steps;
  }
  return line;
}

ProgressCounter::ProgressCounter(std::size_t total, std::function<void(double)> report)
    : total_(total), report_(std::move(report)) {}

void ProgressCounter::add(std::size_t n) {
  if (!report_ || total_ == 0) return;
  const std::size_t before = done_.fetch_add(n), after = before + n;
  // Each new tenth of a percent: often enough that a report that throws (a cancelled trace)
  // stops two million lines within a fraction of a second.
  if (1000 * after / total_ != 1000 * before / total_)
    report_(static_cast<double>(after) / static_cast<double>(total_));
}

std::vector<FieldLine> trace_all(const VectorField& field, const std::vector<Vec3>& seeds, const IntegrationOptions& o) {
  std::vector<FieldLine> lines(seeds.size());
  ProgressCounter progress(seeds.size(), o.progress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      lines[i] = trace(field, seeds[i], o);
      progress.add(1);  // per line: a range can be minutes of lines
    }
  });
  return lines;
}

std::vector<FieldLine> streaklines(const VectorField& field, const std::vector<Vec3>& seeds,
                                   const IntegrationOptions& options, int injections) {
  if (injections < 2 || injections > 1'000'000) throw std::invalid_argument("streaklines need 2 to 10^6 injections");
  if (!(options.t_end > options.t0)) throw std::invalid_argument("streaklines need an end time after the start time");
  std::vector<FieldLine> lines(seeds.size());
  ProgressCounter progress(seeds.size(), options.progress);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, seeds.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      FieldLine& line = lines[i];
      line.direction = Direction::Forward;
      line.forward_end = Termination::TimeEnd;
      for (int k = injections - 1; k >= 0; --k) {  // the newest particle first
        const double release = options.t0 + (options.t_end - options.t0) * k / (injections - 1);
        Vec3 at = seeds[i];
        std::optional<Vec3> velocity = field.at(at, release);
        bool alive = velocity.has_value();
        if (alive && release < options.t_end) {
          IntegrationOptions o = options;
          o.pathline = true;
          o.direction = Direction::Forward;
          o.t0 = release;
          o.max_length = 1e300;  // particles are followed in time, however far they go
          const FieldLine path = trace(field, seeds[i], o);
          alive = path.forward_end == Termination::TimeEnd;
          line.steps += path.steps;
          at = path.points.back();
          velocity = path.velocities.back();  // at t_end
        }
        if (!alive) continue;
        line.points.push_back(at);
        line.times.push_back(release);
        line.velocities.push_back(*velocity);
      }
      progress.add(1);
    }
  });
  return lines;
}

}  // namespace cs::flow
