#include "cs/scene/values.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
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
      throw std::invalid_argument(option + ": width and height must be whole numbers from 1 to " +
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
}  // namespace cs::scene
