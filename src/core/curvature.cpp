#include "cs/core/curvature.h"

#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace cs::core {
namespace {

constexpr std::array<std::pair<CurvatureQuantity, const char*>, 7> kQuantityNames{{
    {CurvatureQuantity::K1, "k1"},
    {CurvatureQuantity::K2, "k2"},
    {CurvatureQuantity::Mean, "mean"},
    {CurvatureQuantity::Gauss, "gauss"},
    {CurvatureQuantity::Radius, "radius"},
    {CurvatureQuantity::ShapeIndex, "shape-index"},
    {CurvatureQuantity::Curvedness, "curvedness"},
}};

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A unit vector normal to the unit vector n.
Vec3 any_tangent(const Vec3& n) {
  const Vec3 axis = std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : (std::abs(n.y) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  return glm::normalize(glm::cross(n, axis));
}

}  // namespace

std::string to_string(CurvatureQuantity q) {
  for (const auto& [quantity, name] : kQuantityNames)
    if (quantity == q) return name;
  return "?";
}

std::optional<CurvatureQuantity> curvature_quantity_from_string(const std::string& s) {
  for (const auto& [quantity, name] : kQuantityNames)
    if (s == name) return quantity;
  return std::nullopt;
}

std::vector<std::string> curvature_quantity_names() {
  std::vector<std::string> names;
  for (const auto& entry : kQuantityNames) names.emplace_back(entry.second);
  return names;
}

bool is_signed(CurvatureQuantity q) {
  return q == CurvatureQuantity::K1 || q == CurvatureQuantity::K2 || q == CurvatureQuantity::Mean ||
         q == CurvatureQuantity::Gauss || q == CurvatureQuantity::ShapeIndex;
}

double value(const Curvature& c, CurvatureQuantity q) {
  switch (q) {
    case CurvatureQuantity::K1: return c.k1;
    case CurvatureQuantity::K2: return c.k2;
    case CurvatureQuantity::Mean: return 0.5 * (c.k1 + c.k2);
    case CurvatureQuantity::Gauss: return c.k1 * c.k2;
    case CurvatureQuantity::Radius: {
      const double k = std::max(std::abs(c.k1), std::abs(c.k2));
      return k > 0 ? 1.0 / k : std::numeric_limits<double>::infinity();
    }
    case CurvatureQuantity::ShapeIndex:
      if (c.k1 == 0 && c.k2 == 0) return std::numeric_limits<double>::quiet_NaN();
      return 2.0 / kPi * std::atan2(c.k1 + c.k2, c.k1 - c.k2);
    case CurvatureQuantity::Curvedness: return std::sqrt(0.5 * (c.k1 * c.k1 + c.k2 * c.k2));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::optional<Curvature> curvature_from_derivatives(const Vec3& su, const Vec3& sv, const Vec3& suu, const Vec3& suv,
                                                    const Vec3& svv, const Vec3& outward) {
  if (!finite(su) || !finite(sv) || !finite(suu) || !finite(suv) || !finite(svv) || !finite(outward)) return std::nullopt;
  const double e = glm::dot(su, su), f = glm::dot(su, sv), g = glm::dot(sv, sv);
  const double det = e * g - f * f;
  if (!(det > 1e-24 * e * g) || !(det > 0)) return std::nullopt;  // degenerate tangents: a pole
  // The second fundamental form against the outward normal, negated: positive where the
  // surface bends away from the normal.
  const double l = -glm::dot(suu, outward), m = -glm::dot(suv, outward), n = -glm::dot(svv, outward);
  // The shape operator W = I^-1 II = [a b; c d] in the (u, v) basis.
  const double a = (g * l - f * m) / det, b = (g * m - f * n) / det;
  const double c = (e * m - f * l) / det, d = (e * n - f * m) / det;
  // Eigenvalues mean +- sqrt(((a - d) / 2)^2 + b c): no cancellation near an umbilic, where
  // mean^2 - K would lose half the digits.
  const double mean = 0.5 * (a + d);
  const double root = std::sqrt(std::max(0.25 * (a - d) * (a - d) + b * c, 0.0));
  Curvature out;
  out.k1 = mean + root;
  out.k2 = mean - root;
  // An eigenvector of W for k1: of (b, k1 - a) and (k1 - d, c) the better conditioned.
  const double x0 = b, y0 = out.k1 - a, x1 = out.k1 - d, y1 = c;
  const double n0 = x0 * x0 + y0 * y0, n1 = x1 * x1 + y1 * y1;
  const double scale = std::abs(out.k1) + std::abs(out.k2);
  Vec3 d1 = n0 >= n1 ? x0 * su + y0 * sv : x1 * su + y1 * sv;
  if (!(std::max(n0, n1) > 1e-24 * scale * scale) || !(glm::length(d1) > 0)) d1 = su;  // an umbilic: any direction
  const Vec3 unit_n = glm::normalize(outward);
  d1 = glm::normalize(d1 - glm::dot(d1, unit_n) * unit_n);
  out.d1 = d1;
  out.d2 = glm::cross(unit_n, d1);
  return out;
}

CurvatureTensor tensor_of(const Curvature& c) {
  const auto entry = [&](int i, int j) {
    return static_cast<float>(c.k1 * c.d1[i] * c.d1[j] + c.k2 * c.d2[i] * c.d2[j]);
  };
  return {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
}

std::optional<Curvature> curvature_from_tensor(const CurvatureTensor& t, const Vec3& normal) {
  const double m[3][3] = {{t.xx, t.xy, t.xz}, {t.xy, t.yy, t.yz}, {t.xz, t.yz, t.zz}};
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) return std::nullopt;
  if (!finite(normal) || !(glm::length(normal) > 0)) return std::nullopt;
  const Vec3 n = glm::normalize(normal);
  const Vec3 e1 = any_tangent(n), e2 = glm::cross(n, e1);
  const auto form = [&](const Vec3& x, const Vec3& y) {
    double s = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s += x[i] * m[i][j] * y[j];
    return s;
  };
  const double a = form(e1, e1), b = form(e1, e2), d = form(e2, e2);
  const double mean = 0.5 * (a + d), root = std::hypot(0.5 * (a - d), b);
  const double theta = 0.5 * std::atan2(2 * b, a - d);
  Curvature c;
  c.k1 = mean + root;
  c.k2 = mean - root;
  c.d1 = std::cos(theta) * e1 + std::sin(theta) * e2;
  c.d2 = glm::cross(n, c.d1);
  return c;
}

CurvatureTensor blend(const CurvatureTensor& a, const CurvatureTensor& b, const CurvatureTensor& c, double wa,
                      double wb, double wc) {
  const auto mix = [&](float CurvatureTensor::*f) {
    return static_cast<float>(wa * a.*f + wb * b.*f + wc * c.*f);
  };
  return {mix(&CurvatureTensor::xx), mix(&CurvatureTensor::yy), mix(&CurvatureTensor::zz),
          mix(&CurvatureTensor::xy), mix(&CurvatureTensor::xz), mix(&CurvatureTensor::yz)};
}

double draft_angle(const Vec3& outward, const Vec3& pull) {
  return std::asin(std::clamp(glm::dot(outward, pull), -1.0, 1.0));
}

DraftClass draft_class(double angle, double required) {
  if (std::abs(angle) <= kVerticalDraft) return DraftClass::Vertical;
  if (angle >= required) return DraftClass::Positive;
  if (angle <= -required) return DraftClass::Negative;
  return DraftClass::InBetween;
}

std::string to_string(DraftClass c) {
  switch (c) {
    case DraftClass::Positive: return "positive";
    case DraftClass::Negative: return "negative";
    case DraftClass::InBetween: return "in-between";
    case DraftClass::Vertical: return "vertical";
  }
  return "?";
}

}  // namespace cs::core
