#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>

namespace cs::io {

// `text` on one line: line breaks and tabs become spaces, other control characters '?'.
// Messages quote what files say (a line of an OFF file, a glTF uri, a VTK attribute), and
// a hostile file's text, or name, must not break the one line the user reads.
[[nodiscard]] inline std::string one_line(std::string text) {
  for (char& c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    else if (u < 0x20 || u == 0x7f) c = '?';
  }
  return text;
}

// A file could not be read or written; what() is one line naming the file and the problem.
class IoError : public std::runtime_error {
 public:
  IoError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(one_line(file.string() + ": " + problem)) {}
};

}  // namespace cs::io
