#include "cs/core/profile.h"

#include <cmath>

namespace cs::core {

// Gauss is cut where exp(-x^2/(2w^2)) < 1e-12: x > w * sqrt(2 * ln(1e12)) ~ 7.43 w.
constexpr double kGaussSupportInWidths = 7.4338;

double Profile::operator()(double x) const {
  switch (kind) {
    case ProfileKind::Hat: return std::max(0.0, 1.0 - std::abs(x) / width);
    case ProfileKind::Box: return std::abs(x) < width ? 1.0 : 0.0;
    case ProfileKind::Gauss: return std::exp(-x * x / (2.0 * width * width));
    case ProfileKind::Ramp: return (x >= 0.0 && x < width) ? 1.0 - x / width : 0.0;
  }
  return 0.0;
}

double Profile::support() const {
  return kind == ProfileKind::Gauss ? kGaussSupportInWidths * width : width;
}

std::string_view to_string(ProfileKind kind) {
  switch (kind) {
    case ProfileKind::Hat: return "hat";
    case ProfileKind::Box: return "box";
    case ProfileKind::Gauss: return "gauss";
    case ProfileKind::Ramp: return "ramp";
  }
  return "?";
}

std::optional<ProfileKind> profile_kind_from_string(std::string_view name) {
  if (name == "hat") return ProfileKind::Hat;
  if (name == "box") return ProfileKind::Box;
  if (name == "gauss") return ProfileKind::Gauss;
  if (name == "ramp") return ProfileKind::Ramp;
  return std::nullopt;
}

}  // namespace cs::core
