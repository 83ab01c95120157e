#pragma once
// Field lines: streamlines (the field frozen at one time) and pathlines (time advances with
// the particle), by RK4 with a fixed step or Dormand-Prince RK45 with error control.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "cs/flow/vector_field.h"

namespace cs::flow {

enum class Integrator { Rk4, Rk45 };
enum class Direction { Forward, Backward, Both };

// Why one end of a line ended.
enum class Termination {
  DomainExit,    // left the domain (the last point is on its boundary)
  Masked,        // ran into a region inside the domain without a field: masked cells (a body), NaNs
  MaxLength,     // reached the length limit
  MaxSteps,      // reached the step limit
  Stagnation,    // the speed fell below the stagnation speed
  StepTooSmall,  // RK45 could not meet the tolerance above the smallest step
  TimeEnd,       // pathlines: reached the end of the time range
};
[[nodiscard]] std::string to_string(Termination t);

struct IntegrationOptions {
  Integrator integrator = Integrator::Rk45;
  Direction direction = Direction::Both;
  bool pathline = false;  // false: a streamline of the field at t0
  double t0 = 0;          // start time (pathlines), or the time of the frozen field
  double t_end = 10;      // pathlines: the time (forward) or t0 - (t_end - t0) (backward) where they stop
  // All lengths in the field's units; 0 picks a default from the domain's diagonal D.
  double step = 0;        // RK4: the fixed step; RK45: the first step (in time units); 0: D / 200 / speed
  double tolerance = 0;   // RK45: largest position error per step; 0: 1e-6 D
  double min_step = 0;    // RK45: smallest step; 0: 1e-9 of the first step
  double max_step = 0;    // RK45: largest step; 0: no limit
  double max_length = 0;  // 0: 4 D
  double max_segment = 0;  // RK45: longest distance between consecutive points (for drawing); 0: D / 100
  int max_steps = 10000;  // per direction
  double stagnation_speed = 1e-10;
  // trace_all and streaklines: called with the fraction of seeds done (0..1), from worker
  // threads, at most once per percent; may be empty.
  std::function<void(double)> progress;
};

// Empty if the options can be used, else one line naming the bad value.
[[nodiscard]] std::string validate(const IntegrationOptions& o);

struct FieldLine {
  std::vector<Vec3> points;   // from the backward end through the seed to the forward end
  std::vector<double> times;  // the integration time at each point
  // The field's vector at each point (at the point's time for pathlines), as the tracers
  // record it: trace() and streaklines() from their own evaluations, the surface tracer the
  // tangential field it follows; zero at a seed where the field is undefined (a line of one
  // point). Empty for lines made otherwise.
  std::vector<Vec3> velocities;
  std::vector<double> speeds;  // the field's speed at each point, where the tracer knows it (surfaces); else empty
  std::size_t seed_index = 0;  // where the seed is in `points`
  Direction direction = Direction::Both;  // which ends were integrated (and have a reason)
  Termination forward_end = Termination::MaxSteps, backward_end = Termination::MaxSteps;
  int steps = 0;  // accepted steps, both directions
  [[nodiscard]] double length() const;
};

// Counts finished work from worker threads and reports each new tenth of a percent.
class ProgressCounter {
 public:
  ProgressCounter(std::size_t total, std::function<void(double)> report);
  void add(std::size_t n);

 private:
  std::size_t total_;
  std::function<void(double)> report_;
  std::atomic<std::size_t> done_{0};
};

// One line from `seed` (which must lie in the field's domain for the line to have length).
[[nodiscard]] FieldLine trace(const VectorField& field, const Vec3& seed, const IntegrationOptions& options);
// One line per seed, in parallel (TBB); the result does not depend on the thread count.
[[nodiscard]] std::vector<FieldLine> trace_all(const VectorField& field, const std::vector<Vec3>& seeds,
                                               const IntegrationOptions& options);

// Streaklines: at each seed, particles are released at `injections` times evenly from
// options.t0 to options.t_end (the first at t0, the last at t_end) and carried forward as
// pathlines to t_end; a streakline is where those particles are at t_end, newest (at the
// seed) first. Particles that left the field before t_end are dropped. `times` holds each
// particle's release time, `velocities` the field at each particle at t_end.
[[nodiscard]] std::vector<FieldLine> streaklines(const VectorField& field, const std::vector<Vec3>& seeds,
                                                 const IntegrationOptions& options, int injections);

}  // namespace cs::flow
