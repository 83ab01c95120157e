#pragma once
// An independent, deliberately naive evaluation of the spec's formulas for tests: every
// maximum summed (no support window), prototypes written out again, vectors by hand.
// It shares no code with cs::core beyond the parameter structs.
#include <cmath>

#include <cs/core/mapping_function.h>

namespace cs::test {

inline double ref_prototype(core::ProfileKind kind, double w, double x) {
  switch (kind) {
    case core::ProfileKind::Hat: return std::fabs(x) < w ? 1.0 - std::fabs(x) / w : 0.0;
    case core::ProfileKind::Box: return std::fabs(x) < w ? 1.0 : 0.0;
    case core::ProfileKind::Gauss: return std::exp(-0.5 * (x / w) * (x / w));
    case core::ProfileKind::Ramp: return (0.0 <= x && x < w) ? (w - x) / w : 0.0;
  }
  return NAN;
}

// Eq. 3 with all imax + 1 terms, imax = floor(pi / spacing) unless given, unit weights
// unless given (cyclic).
inline double ref_mapping(const core::MappingFunction& g, double alpha) {
  const int imax = g.imax ? *g.imax : static_cast<int>(std::floor(M_PI / g.spacing + 1e-9));
  double sum = 0;
  for (int i = 0; i <= imax; ++i) {
    const double w = g.weights.empty() ? 1.0 : g.weights[i % g.weights.size()];
    sum += w * ref_prototype(g.profile.kind, g.profile.width, alpha - i * g.spacing);
  }
  return sum;
}

struct V3 {
  double x, y, z;
};
inline double ref_dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 ref_scale(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 ref_sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 ref_cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 ref_unit(V3 a) { return ref_scale(1.0 / std::sqrt(ref_dot(a, a)), a); }

}  // namespace cs::test
