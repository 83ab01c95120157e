#include "cs/scene/values.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

namespace cs::scene {
namespace {

std::vector<double> numbers(const std::string& option, const std::string& text, char sep,
                            std::size_t count, const std::string& form) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(sep, start);
    const std::string part = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || !std::isfinite(v))
      throw std::invalid_argument(option + ": expected " + form + ", got '" + text + "'");
    out.push_back(v);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (out.size() != count)
    throw std::invalid_argument(option + ": expected " + form + ", got '" + text + "'");
  return out;
}

}  // namespace

core::Vec3 parse_vec3(const std::string& option, const std::string& text) {
  const auto v = numbers(option, text, ',', 3, "x,y,z");
  return {v[0], v[1], v[2]};
}

std::pair<double, double> parse_pair(const std::string& option, const std::string& text) {
  const auto v = numbers(option, text, ',', 2, "two numbers a,b");
  return {v[0], v[1]};
}

std::pair<int, int> parse_size(const std::string& option, const std::string& text) {
  constexpr int kMaxSide = 100000;
  const auto v = numbers(option, text, 'x', 2, "WIDTHxHEIGHT such as 800x600");
  for (double d : v)
    if (d != std::floor(d) || d < 1 || d > kMaxSide)
      throw std::invalid_argument(option + ": width and height must be whole numbers of pixels from 1 to " +
                                  std::to_string(kMaxSide) + ", got '" + text + "'");
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

std::array<int, 3> parse_dims(const std::string& option, const std::string& text) {
  const auto v = numbers(option, text, 'x', 3, "NXxNYxNZ such as 128x64x64");
  for (double d : v)
    if (d != std::floor(d) || d < 2 || d > 4096)
      throw std::invalid_argument(option + ": each dimension must be a whole number from 2 to 4096, got '" + text + "'");
  if (v[0] * v[1] * v[2] > 2e9) throw std::invalid_argument(option + ": " + text + " is too many samples");
  return {static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2])};
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& x : names) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace cs::scene

namespace cs::scene {
std::string format_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

std::string exact_number(double x) {
  char b[32];
  const auto [end, ec] = std::to_chars(b, b + sizeof b, x);  // the shortest that reads back exactly
  return ec == std::errc() ? std::string(b, end) : format_number(x);
}

bool Range::contains(double v) const {
  return std::isfinite(v) && (lo_in ? lo <= v : lo < v) && (hi_in ? v <= hi : v < hi);
}

std::string Range::text() const {
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    if (lo_in == hi_in)
      return "between " + exact_number(lo) + " and " + exact_number(hi) + u + (lo_in ? ", inclusive" : ", exclusive");
    return (lo_in ? "at least " : "above ") + exact_number(lo) + (hi_in ? " and at most " : " and below ") +
           exact_number(hi) + u;
  }
  if (has_lo) return (lo_in ? "at least " : "above ") + exact_number(lo) + u;
  if (has_hi) return (hi_in ? "at most " : "below ") + exact_number(hi) + u;
  return "a finite number" + (unit.empty() ? "" : " of" + u);
}

Range inclusive(double lo, double hi, std::string unit) { return {lo, hi, true, true, std::move(unit)}; }
Range exclusive(double lo, double hi, std::string unit) { return {lo, hi, false, false, std::move(unit)}; }
Range above_at_most(double lo, double hi, std::string unit) { return {lo, hi, false, true, std::move(unit)}; }
Range at_least(double lo, std::string unit) {
  return {lo, std::numeric_limits<double>::infinity(), true, false, std::move(unit)};
}
Range above(double lo, std::string unit) {
  return {lo, std::numeric_limits<double>::infinity(), false, false, std::move(unit)};
}
Range any_finite(std::string unit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {-kInf, kInf, false, false, std::move(unit)};
}

void check_number(const std::string& option, double v, const Range& range, const std::string& what,
                  const std::string& note) {
  if (range.contains(v)) return;
  throw std::invalid_argument(option + ": " + (what.empty() ? "" : what + " ") + "must be " + range.text() + note +
                              ", got " + exact_number(v));
}

void check_count(const std::string& option, long long v, long long lo, long long hi, const std::string& unit,
                 const std::string& what, const std::string& note) {
  if (lo <= v && v <= hi) return;
  throw std::invalid_argument(option + ": " + (what.empty() ? "" : what + " ") + "must be from " + std::to_string(lo) +
                              " to " + std::to_string(hi) + (unit.empty() ? "" : " " + unit) + note + ", got " +
                              std::to_string(v));
}
}  // namespace cs::scene
