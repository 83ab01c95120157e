#pragma once
// Evenly spaced field lines in 3D, after Jobard and Lefer (1997): lines are started only
// farther than `separation` from every line so far, and each is cut where it comes closer
// than `separation * test_ratio` to an earlier one. Sequential, so the result is the
// same on every run.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "cs/flow/integrate.h"

namespace cs::flow {

struct EvenSpacing {
  double separation = 0;    // 0: 1/20 of the domain's diagonal
  double test_ratio = 0.5;  // lines end this fraction of the separation from others
  int candidates = 2000;    // random seed candidates tried, in order (and the lines' own neighbours)
  std::uint64_t seed = 1;
  int max_lines = 100000;
};

[[nodiscard]] std::vector<FieldLine> evenly_spaced_lines(const VectorField& field, const IntegrationOptions& options,
                                                         const EvenSpacing& spacing);

// The method on any space lines live in (3D, a surface).
struct EvenSpace {
  // The seed moved into the space (onto a surface), or nullopt where there is no field.
  std::function<std::optional<Vec3>(const Vec3&)> place;
  // The line from a placed seed; points closer than a quarter of the separation.
  std::function<FieldLine(const Vec3&)> trace;
  // Unit directions across the line at p (tangent t) in which neighbours are seeded.
  std::function<std::vector<Vec3>(const Vec3& p, const Vec3& t)> sides;
};
// `separation` > 0; candidates are tried in order after the neighbours of accepted lines.
[[nodiscard]] std::vector<FieldLine> evenly_spaced(const EvenSpace& space, const std::vector<Vec3>& candidates,
                                                   double separation, const EvenSpacing& spacing);

}  // namespace cs::flow
