#pragma once
// Differential geometry of a surface point: principal curvatures and directions, the
// quantities derived from them, and the draft angle against a pull direction. Pure math;
// the geometry modules say where the derivatives come from (closed forms, the B-rep, a
// mesh estimator). Sign: a curvature is positive where the surface bends away from its
// outward normal (a sphere seen from outside: +1/r), negative where it bends towards it.
#include <optional>
#include <string>
#include <vector>

#include "cs/core/math.h"

namespace cs::core {

struct Curvature {
  double k1 = 0, k2 = 0;  // principal curvatures, k1 >= k2, 1/model units
  Vec3 d1{0}, d2{0};      // unit principal directions (tangent); arbitrary at an umbilic
};

enum class CurvatureQuantity { K1, K2, Mean, Gauss, Radius, ShapeIndex, Curvedness };
[[nodiscard]] std::string to_string(CurvatureQuantity q);  // "k1", "k2", "mean", "gauss", "radius", "shape-index", "curvedness"
[[nodiscard]] std::optional<CurvatureQuantity> curvature_quantity_from_string(const std::string& s);
[[nodiscard]] std::vector<std::string> curvature_quantity_names();
// Signed quantities take a diverging colour map with zero in the middle.
[[nodiscard]] bool is_signed(CurvatureQuantity q);

// mean (k1 + k2) / 2; gauss k1 k2; radius 1 / max(|k1|, |k2|) (+inf where flat);
// shape index (2 / pi) atan((k1 + k2) / (k1 - k2)) in [-1, 1] (+1 a cap, -1 a cup, 0 a
// symmetric saddle, +-1 at umbilics; NaN where flat, where it is undefined);
// curvedness sqrt((k1^2 + k2^2) / 2).
[[nodiscard]] double value(const Curvature& c, CurvatureQuantity q);

// From the first and second derivatives of a parametrisation S(u, v) and the outward unit
// normal at that point; nullopt where the tangents are degenerate (a pole) or not finite.
[[nodiscard]] std::optional<Curvature> curvature_from_derivatives(const Vec3& su, const Vec3& sv, const Vec3& suu,
                                                                  const Vec3& suv, const Vec3& svv,
                                                                  const Vec3& outward);

// The curvature tensor k1 d1 d1^T + k2 d2 d2^T (symmetric, in world space), what meshes
// store per vertex and interpolate, single precision.
struct CurvatureTensor {
  float xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};
[[nodiscard]] CurvatureTensor tensor_of(const Curvature& c);
// The principal curvatures of a tensor restricted to the plane normal to `normal` (unit):
// an interpolated tensor is projected onto the interpolated normal's tangent plane first.
// nullopt where an entry is not finite.
[[nodiscard]] std::optional<Curvature> curvature_from_tensor(const CurvatureTensor& t, const Vec3& normal);
// Weighted sum of tensors (barycentric interpolation).
[[nodiscard]] CurvatureTensor blend(const CurvatureTensor& a, const CurvatureTensor& b, const CurvatureTensor& c,
                                    double wa, double wb, double wc);

// Draft: the angle between the surface and the pull direction, radians in [-pi/2, pi/2]:
// asin(n . pull) for the outward unit normal n and unit pull. Positive: the surface faces
// along the pull (it leaves the mould); zero: parallel to the pull (vertical walls).
[[nodiscard]] double draft_angle(const Vec3& outward, const Vec3& pull);
enum class DraftClass { Positive, Negative, InBetween, Vertical };
// Against a required draft A > 0: positive (>= A), negative (<= -A), vertical (within
// kVerticalDraft of 0), else in between.
[[nodiscard]] DraftClass draft_class(double angle, double required);
inline constexpr double kVerticalDraft = radians(0.01);
[[nodiscard]] std::string to_string(DraftClass c);  // "positive", "negative", "in-between", "vertical"

}  // namespace cs::core
