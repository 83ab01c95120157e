#include "cs/flow/seeding.h"

#include <random>
#include <stdexcept>

namespace cs::flow {

std::vector<Vec3> rake(const Vec3& a, const Vec3& b, int n) {
  if (n < 1) throw std::invalid_argument("a rake needs at least one seed");
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) out.push_back(n == 1 ? a : a + (b - a) * (static_cast<double>(i) / (n - 1)));
  return out;
}

std::vector<Vec3> random_in_box(const geom::Bounds& box, int n, std::uint64_t seed) {
  if (n < 0) throw std::invalid_argument("the number of random seeds must not be negative");
  std::mt19937_64 rng(seed);
  // Uniform in [0, 1) from the top 53 bits: the same numbers on every platform.
  const auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    const double x = uniform(), y = uniform(), z = uniform();
    out.push_back(box.lo + Vec3{x, y, z} * (box.hi - box.lo));
  }
  return out;
}

std::vector<Vec3> plane_grid(const Vec3& origin, const Vec3& u, const Vec3& v, int nu, int nv) {
  if (nu < 1 || nv < 1) throw std::invalid_argument("a seed grid needs at least 1 x 1 points");
  std::vector<Vec3> out;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      out.push_back(origin + (nu == 1 ? 0.5 : static_cast<double>(i) / (nu - 1)) * u +
                    (nv == 1 ? 0.5 : static_cast<double>(j) / (nv - 1)) * v);
  return out;
}

}  // namespace cs::flow
