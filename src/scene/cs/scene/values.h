#pragma once
// Parsing the command line's compound values; each throws std::invalid_argument with a
// message that names the option and what was expected.
#include <array>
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

}  // namespace cs::scene
