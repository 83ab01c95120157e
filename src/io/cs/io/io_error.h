#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cs::io {

// `text` on one line that a terminal shows as it is: line breaks and tabs become spaces,
// other control characters (C0, DEL, and C1 such as U+009B, which some terminals take as an
// escape) and bytes that are not UTF-8 become '?'; well-formed UTF-8 (a file named in
// another script) is kept. Messages quote what files say (a line of an OFF file, a glTF uri,
// a VTK attribute), and a hostile file's text, or name, must not break the user's one line.
[[nodiscard]] std::string one_line(std::string_view text);

// A file could not be read or written; what() is one line naming the file and the problem.
class IoError : public std::runtime_error {
 public:
  IoError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(one_line(file.string() + ": " + problem)) {}
};

}  // namespace cs::io
