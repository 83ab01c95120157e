#include "vtk_legacy_cells.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <cs/io/io_error.h>

namespace cs::ugrid {

namespace {
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}
}  // namespace

void check_vtk_legacy_cells(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);  // "# vtk DataFile Version M.m": VTK reads the cell lists by M
  const auto at = line.find("Version");
  const long major = at == std::string::npos ? 0 : std::strtol(line.c_str() + at + 7, nullptr, 10);
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    keyword = upper(keyword);
    if (keyword != "CELLS" && keyword != "POLYGONS" && keyword != "LINES" && keyword != "VERTICES" &&
        keyword != "TRIANGLE_STRIPS")
      continue;
    // The two counts, read as VTK reads them: on the next lines where the keyword's has none.
    const auto count = [&](long long& v) {
      if (words >> v) return true;
      words.clear(), words.str("");
      return static_cast<bool>(in >> v);
    };
    long long cells = 0, numbers = 0;
    if (!count(cells) || !count(numbers)) return;  // VTK says what is wrong with it
    if (major >= 5 && words.str().empty()) std::getline(in, line);  // the rest of the counts' line
    if (major >= 5) {  // "CELLS offsets connectivity", then an OFFSETS and a CONNECTIVITY array
      std::string next, word;
      std::getline(in, next);
      std::istringstream(next) >> word;
      if (upper(word) != "OFFSETS")
        throw io::IoError(file, keyword + " is not followed by its OFFSETS (the cell lists of a version " +
                                    std::to_string(major) + " file)");
    } else if (cells < 0 || numbers < cells) {
      throw io::IoError(file, keyword + " says " + std::to_string(cells) + " cells in " + std::to_string(numbers) +
                                  " numbers: each cell takes at least one (its count)");
    }
  }
}

}  // namespace cs::ugrid
