#pragma once
// Where field lines start.
#include <cstdint>
#include <vector>

#include <cs/geom/ray.h>

namespace cs::flow {

using core::Vec3;

// n points evenly from a to b (both ends included; n >= 1: a alone).
[[nodiscard]] std::vector<Vec3> rake(const Vec3& a, const Vec3& b, int n);
// n points uniformly in the box, reproducible from `seed`.
[[nodiscard]] std::vector<Vec3> random_in_box(const geom::Bounds& box, int n, std::uint64_t seed);
// nu x nv points of the parallelogram origin + s u + t v, s, t in [0, 1].
[[nodiscard]] std::vector<Vec3> plane_grid(const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv);

}  // namespace cs::flow
