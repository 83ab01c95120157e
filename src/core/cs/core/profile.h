#pragma once
// The prototype p(x) of one maximum of a mapping function (spec section 1).
#include <optional>
#include <string>
#include <string_view>

namespace cs::core {

enum class ProfileKind {
  Hat,    // p(x) = max(0, 1 - |x|/w)
  Box,    // p(x) = 1 for |x| < w, else 0
  Gauss,  // p(x) = exp(-x^2 / (2 w^2))
  Ramp,   // p(x) = 1 - x/w for 0 <= x < w, else 0 (one sharp edge at x = 0)
};

// A prototype: its shape and its width w in radians (w > 0).
struct Profile {
  ProfileKind kind = ProfileKind::Gauss;
  double width = 0.05;

  // p(x), x in radians.
  [[nodiscard]] double operator()(double x) const;
  // Half-width of the interval outside which p is zero (Gauss: below 1e-12).
  [[nodiscard]] double support() const;

  bool operator==(const Profile&) const = default;
};

[[nodiscard]] std::string_view to_string(ProfileKind kind);
// "hat", "box", "gauss", "ramp"; nullopt for anything else.
[[nodiscard]] std::optional<ProfileKind> profile_kind_from_string(std::string_view name);

}  // namespace cs::core
