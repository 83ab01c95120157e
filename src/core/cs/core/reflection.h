#pragma once
// Reflection vectors (spec section 3). All vectors are unit length and point away from
// the shaded point: L to the light, V to the viewer.
#include <span>
#include <vector>

#include "cs/core/math.h"

namespace cs::core {

using VecN = std::vector<double>;  // a vector of R^n, n >= 2

// Mirror reflection of L about the unit normal N: 2 (N.L) N - L (GLSL reflect(-L, N)).
[[nodiscard]] Vec3 mirror_reflection(const Vec3& normal, const Vec3& to_light);

// Eq. 6 for a k-manifold in R^n: R = -L_T + |L_N| L1(V_N), with the tangent space spanned
// by `tangents` (k vectors of R^n, 1 <= k < n, linearly independent; need not be
// orthonormal). Where V lies in the tangent space (V_N = 0) the normal part is 0.
[[nodiscard]] VecN manifold_reflection(std::span<const VecN> tangents, const VecN& to_light,
                                       const VecN& to_viewer);

// Eq. 7: R.V for a curve in R^3 with unit tangent T (k = 1, n = 3), in closed form.
[[nodiscard]] double curve_reflection_cosine(const Vec3& tangent, const Vec3& to_light,
                                             const Vec3& to_viewer);

// Dot product and Euclidean norm in R^n.
[[nodiscard]] double dot(const VecN& a, const VecN& b);
[[nodiscard]] double norm(const VecN& a);

}  // namespace cs::core
