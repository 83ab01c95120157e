#include "vtk_legacy_cells.h"

#include <boost/algorithm/string/predicate.hpp>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include <cs/io/io_error.h>

namespace cs::ugrid {

namespace {

// The file's lines, each cut to its first kKept bytes: a binary array can run for the whole
// file without a line end, and must not become a string as large as the file here, outside
// the reader child's memory budget. A cell list's line is short; where its counts are not
// in the kept start, they are read on from the stream.
class LineStarts {
 public:
  static constexpr std::streamsize kKept = 256;

  explicit LineStarts(const std::filesystem::path& file) : in_(file, std::ios::binary) {}

  // The next line's start; false at the end of the file.
  bool next(std::string& start) {
    if (mid_line_) in_.clear(), in_.ignore(std::numeric_limits<std::streamsize>::max(), '\n');  // a count may have failed
    char kept[kKept];
    in_.getline(kept, kKept);
    if (in_.bad() || (in_.fail() && in_.gcount() == 0)) return false;
    mid_line_ = in_.fail();  // kKept - 1 bytes kept before a line end
    // getline ends the kept bytes with a NUL; a binary line may hold its own before that
    start.assign(kept, mid_line_ ? static_cast<std::size_t>(in_.gcount()) : std::char_traits<char>::length(kept));
    if (mid_line_) {
      in_.clear();
      // A word the cut split (a count: "1|5") is given back to the stream whole.
      const auto space = start.find_last_of(" \t\r");
      if (space != std::string::npos && space + 1 < start.size()) {
        in_.seekg(-static_cast<std::streamoff>(start.size() - space - 1), std::ios::cur);
        start.resize(space + 1);
      }
    }
    return true;
  }
  // The stream after the last line's start, to read on from (the next `next` begins on the
  // line after the one this reading ends in).
  std::istream& read_on() {
    mid_line_ = true;
    return in_;
  }

 private:
  std::ifstream in_;
  bool mid_line_ = false;
};

constexpr const char* kCellLists[] = {"CELLS", "POLYGONS", "LINES", "VERTICES", "TRIANGLE_STRIPS"};

// Whether `line` (its first word `keyword`) starts a cell list. VTK tells a keyword by its
// start, in any case, where it expects one ("cellsX 5 1" is CELLS); a word that only starts
// as one counts here where two integers alone follow it, since a FIELD array's header
// ("LinesDir 3 1 float") has its type after them.
bool is_cell_list(const std::string& keyword, const std::string& line) {
  for (const char* list : kCellLists)
    if (boost::algorithm::iequals(keyword, list)) return true;
  const auto starts_one = [&](const char* list) { return boost::algorithm::istarts_with(keyword, list); };
  if (std::none_of(std::begin(kCellLists), std::end(kCellLists), starts_one)) return false;
  std::istringstream rest(line);
  std::string word;
  long long a = 0, b = 0;
  rest >> word >> a >> b;
  return rest && !(rest >> word);
}

}  // namespace

// One pass over the lines, before the reader child's (the test's 64 MiB file takes under
// 0.1 s from the page cache), beside which VTK's own parse is the cost.
void check_vtk_legacy_cells(const std::filesystem::path& file) {
  LineStarts lines(file);
  std::string line;
  if (!lines.next(line)) return;
  // "# vtk DataFile Version M.m": VTK reads the cell lists by M
  const auto at = line.find("Version");
  const long major = at == std::string::npos ? 0 : std::strtol(line.c_str() + at + 7, nullptr, 10);
  if (!lines.next(line)) return;  // the title: any text
  while (lines.next(line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (!is_cell_list(keyword, line)) continue;
    // The two counts, read as VTK reads them: on the next lines where the keyword's has none.
    const auto count = [&](long long& v) {
      if (words >> v) return true;
      return words.eof() && static_cast<bool>(lines.read_on() >> v);  // not a word that is no count
    };
    long long cells = 0, numbers = 0;
    if (!count(cells) || !count(numbers)) continue;  // VTK says what is wrong with them
    if (major >= 5) {  // "CELLS offsets connectivity", then an OFFSETS and a CONNECTIVITY array
      std::string word;  // the next word, wherever it is, as VTK reads it
      if (!(words >> std::setw(LineStarts::kKept) >> word)) lines.read_on() >> std::setw(LineStarts::kKept) >> word;
      if (!boost::algorithm::iequals(word, "OFFSETS"))
        throw io::IoError(file, keyword + " is not followed by its OFFSETS (the cell lists of a version " +
                                    std::to_string(major) + " file)");
    } else if (cells < 0 || numbers < cells) {
      throw io::IoError(file, keyword + " says " + std::to_string(cells) + " cells in " + std::to_string(numbers) +
                                  " numbers: each cell takes at least one (its count)");
    }
  }
}

}  // namespace cs::ugrid
