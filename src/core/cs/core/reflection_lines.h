#pragma once
// Classic reflection lines ("zebra" stripes), as CAD tools draw them: the surface mirrors
// a tunnel of parallel light tubes that surrounds it, fixed to the viewer. A point shows
// the tube that its reflected view ray R_v = 2 (N.V) N - V points at; with the tubes far
// away, that depends only on R_v's angle about the tube axis A, measured in the plane
// perpendicular to A from the image's up (horizontal tubes) or its right (vertical tubes).
// Spacing the mapping function's maxima evenly over that angle gives evenly spaced tubes.
#include <optional>

#include "cs/core/math.h"

namespace cs::core {

// The cosine of R_v's angle about the tube axis: horizontal tubes lie along the image's
// right (A = U x V), vertical ones along its up (A = U). nullopt where R_v runs along A.
// All vectors unit length; N faces the viewer.
[[nodiscard]] std::optional<double> reflection_line_cosine(const Vec3& normal, const Vec3& to_viewer,
                                                           const Vec3& up, bool vertical);

// The cosine of a unit vector's angle about the tube axis, measured as above: R_v's for
// reflection lines, the normal's own for highlight lines (Beier and Chen 1994: where a
// surface's normal line meets one of a set of parallel linear lights; with the lights far
// away that depends only on the normal's angle about their direction). nullopt where the
// vector runs along the axis.
[[nodiscard]] std::optional<double> tube_angle_cosine(const Vec3& direction, const Vec3& to_viewer, const Vec3& up,
                                                      bool vertical);

// A curve's reflection lines: those of the normal in the plane of V and T (the normal that
// faces the viewer most), as for a thin tube along the curve. nullopt where V runs along T.
[[nodiscard]] std::optional<double> curve_reflection_line_cosine(const Vec3& tangent, const Vec3& to_viewer,
                                                                 const Vec3& up, bool vertical);

// A curve's highlight lines: tube_angle_cosine of the normal in the plane of V and T.
[[nodiscard]] std::optional<double> curve_normal_tube_cosine(const Vec3& tangent, const Vec3& to_viewer,
                                                             const Vec3& up, bool vertical);

}  // namespace cs::core
