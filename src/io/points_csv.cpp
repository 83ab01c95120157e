#include "cs/io/points_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "cs/io/io_error.h"

namespace cs::io {
namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}
}  // namespace

std::vector<core::Vec3> read_points_csv(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw IoError(file, "no such file");
  std::ifstream in(file);
  if (!in) throw IoError(file, "cannot be opened for reading");
  std::vector<core::Vec3> points;
  int number = 0;
  bool header_allowed = true;
  for (std::string raw; std::getline(in, raw);) {
    ++number;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    double v[3];
    std::size_t start = 0;
    int n = 0;
    bool ok = true;
    for (; n < 3 && ok; ++n) {
      const std::size_t comma = n < 2 ? line.find(',', start) : line.size();
      if (comma == std::string::npos) {
        ok = false;
        break;
      }
      const std::string field = trim(line.substr(start, comma - start));
      const auto r = std::from_chars(field.data(), field.data() + field.size(), v[n]);
      ok = r.ec == std::errc() && r.ptr == field.data() + field.size() && !field.empty();
      start = comma + 1;
    }
    if (!ok || n != 3) {
      if (header_allowed) {  // a line of column names
        header_allowed = false;
        continue;
      }
      throw IoError(file, "line " + std::to_string(number) + ": expected x,y,z, got '" + line + "'");
    }
    header_allowed = false;
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      throw IoError(file, "line " + std::to_string(number) + ": non-finite coordinate");
    points.emplace_back(v[0], v[1], v[2]);
  }
  if (points.empty()) throw IoError(file, "holds no points");
  return points;
}

}  // namespace cs::io
