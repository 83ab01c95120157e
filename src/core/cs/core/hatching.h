#pragma once
// The angle behind hatched cycle shading (spec section 2): the cosine of the angle, in
// the image plane, between the projected reflection vector and the image's up vector.
// V (to the viewer), R, U (image up), X (image right) are unit vectors.
#include <optional>

#include "cs/core/mapping_function.h"
#include "cs/core/reflection.h"

namespace cs::core {

// Eq. 4, any dimension: L1(R_V) . U'_V with U'_V, X'_V the orthonormalised projections of
// U and X normal to V. nullopt where R_V vanishes (perfect or opposite reflection).
[[nodiscard]] std::optional<double> hatch_cosine(const VecN& reflection, const VecN& to_viewer,
                                                 const VecN& up, const VecN& right);

// Eq. 5, n = 3, without cross products (Binet-Cauchy):
// (R.U - (V.U)(R.V)) / (sqrt(1 - (R.V)^2) sqrt(1 - (V.U)^2)). `r_dot_v` is R.V, known
// from the cycle term. nullopt where |R.V| = 1.
[[nodiscard]] std::optional<double> hatch_cosine_3d(const Vec3& reflection, double r_dot_v,
                                                    const Vec3& to_viewer, const Vec3& up);

// Eq. 5 literally, with cross products: L1(V x R) . L1(V x U). For tests and reference.
[[nodiscard]] std::optional<double> hatch_cosine_cross(const Vec3& reflection, const Vec3& to_viewer,
                                                       const Vec3& up);

// Eq. 8, curves in R^3: L1(V x T) . L1(V x U) from the unit tangent T, as the absolute
// value, so that f_h(d) = g_h(arccos(d)) is even in d whatever the sign of T.
[[nodiscard]] std::optional<double> curve_hatch_cosine(const Vec3& tangent, const Vec3& to_viewer,
                                                       const Vec3& up);

// The weight that fades the hatching out around perfect and opposite reflection, built from
// the first and last prototype of g_c: 1 - clamp(p(alpha) + p(alpha - imax * spacing)).
[[nodiscard]] double hatch_fade(const MappingFunction& g_c, double alpha);

}  // namespace cs::core
