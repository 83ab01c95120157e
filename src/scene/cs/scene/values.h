#pragma once
// Parsing the command line's compound values; each throws std::invalid_argument with a
// message that names the option and what was expected.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include <cs/core/math.h>

namespace cs::scene {

// "a, b, c": a list of names for a message or a help text.
[[nodiscard]] std::string join(const std::vector<std::string>& names);
// A number as a person writes it: 0.5, 2, 1e-06.
[[nodiscard]] std::string format_number(double x);
// A number as the command line writes it for a program to read: the shortest text that
// reads back as the same double (0.1, -0.66666666666666663).
[[nodiscard]] std::string exact_number(double x);

// "x,y,z" -> vector.
[[nodiscard]] core::Vec3 parse_vec3(const std::string& option, const std::string& text);
// "WxH" -> width, height (each 1 .. 100000).
[[nodiscard]] std::pair<int, int> parse_size(const std::string& option, const std::string& text);
// "NXxNYxNZ", each 2..4096.
[[nodiscard]] std::array<int, 3> parse_dims(const std::string& option, const std::string& text);
// "a,b" -> pair of numbers.
[[nodiscard]] std::pair<double, double> parse_pair(const std::string& option, const std::string& text);

// The numbers an option accepts, and the words its messages state them in: "between 0 and
// 90 degrees, exclusive", "between 1 and 1000 pixels, inclusive", "above 0 and at most 1000
// percent", "at least 0.5 and below 2", "at least 0 world units", "a finite number of
// degrees". NaN and the infinities lie in none.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_in = true, hi_in = true;  // whether lo and hi themselves are accepted
  std::string unit;                 // "degrees", "pixels"; empty for a plain factor or weight
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string text() const;
};
[[nodiscard]] Range inclusive(double lo, double hi, std::string unit = "");
[[nodiscard]] Range exclusive(double lo, double hi, std::string unit = "");
// (lo, hi]: above lo, at most hi.
[[nodiscard]] Range above_at_most(double lo, double hi, std::string unit = "");
// [lo, inf) and (lo, inf), finite.
[[nodiscard]] Range at_least(double lo, std::string unit = "");
[[nodiscard]] Range above(double lo, std::string unit = "");
// Any finite number.
[[nodiscard]] Range any_finite(std::string unit = "");

// Throws std::invalid_argument("OPTION: WHAT must be RANGE NOTE, got V") unless `range`
// contains v (`what` may be empty; `note` is put after the range, e.g. " (0: none)"); V is
// written exactly, so that a value just outside a bound does not read as the bound.
void check_number(const std::string& option, double v, const Range& range, const std::string& what = "",
                  const std::string& note = "");
// The same for a whole number: "from LO to HI UNIT" (both accepted).
void check_count(const std::string& option, long long v, long long lo, long long hi, const std::string& unit = "",
                 const std::string& what = "", const std::string& note = "");

}  // namespace cs::scene
