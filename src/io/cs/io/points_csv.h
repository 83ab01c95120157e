#pragma once
// Points from a CSV file: one "x,y,z" a line; blank lines, '#' comments and one header
// line of names are skipped. Throws IoError naming the file, the line and the problem.
#include <filesystem>
#include <vector>

#include <cs/core/math.h>

namespace cs::io {

[[nodiscard]] std::vector<core::Vec3> read_points_csv(const std::filesystem::path& file);

}  // namespace cs::io
