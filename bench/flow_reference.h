#pragma once
// An independent reference streamline for the flow benchmark: Boost.Odeint's
// Runge-Kutta-Fehlberg 7(8), absolute and relative tolerance 1e-12, on dx/ds = v / |v|, so the
// curve is parametrised by arc length and "the point at length L" is exact (odeint ends its
// last step on s = L). It shares nothing with cycleshade's tracer but the field's at().
#include <array>
#include <cmath>
#include <optional>

#include <boost/numeric/odeint.hpp>
#include <glm/geometric.hpp>

#include <cs/flow/vector_field.h>

namespace cs::bench {

// The point at arc length `length` from `seed`, or nullopt if the curve comes nearer than
// `margin` to the domain's boundary (or leaves the field) on the way: such lines are not
// compared, as a tracer may fairly end them at the edge.
// (GCC sees Boost's default-constructed stepper state as uninitialised when inlining its copy.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
inline std::optional<flow::Vec3> reference_end(const flow::VectorField& field, const flow::Vec3& seed, double length,
                                               double margin) {
  using State = std::array<double, 3>;
  namespace odeint = boost::numeric::odeint;
  const geom::Bounds box = field.domain();
  bool lost = false;
  const auto tangent = [&](const State& x, State& dxds, double) {
    const auto v = field.at({x[0], x[1], x[2]}, 0);
    const double speed = v ? glm::length(*v) : 0.0;
    if (!(speed > 0)) {  // odeint cannot stop early: freeze the point and drop the line
      lost = true;
      dxds = {0, 0, 0};
      return;
    }
    dxds = {v->x / speed, v->y / speed, v->z / speed};
  };
  const auto near_edge = [&](const State& x, double) {
    for (int a = 0; a < 3; ++a)
      if (x[static_cast<std::size_t>(a)] - box.lo[a] < margin || box.hi[a] - x[static_cast<std::size_t>(a)] < margin)
        lost = true;
  };
  State x{seed.x, seed.y, seed.z};
  odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_fehlberg78<State>>(1e-12, 1e-12), tangent, x,
                             0.0, length, 1e-3 * length, near_edge);
  if (lost) return std::nullopt;
  return flow::Vec3{x[0], x[1], x[2]};
}
#pragma GCC diagnostic pop

}  // namespace cs::bench
