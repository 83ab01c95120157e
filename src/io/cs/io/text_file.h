#pragma once
// A small text file (a preset, a camera) read whole, and parsed with its errors naming it.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "cs/io/io_error.h"

namespace cs::io {

// The file's bytes; throws IoError "cannot open WHAT" (`what`: "preset file", ...).
[[nodiscard]] std::string read_text_file(const std::filesystem::path& file, const std::string& what);

// The file's last line that is not blank, without its line end and trailing spaces, looked
// for in its last `window` bytes (a check that a file ends as its format ends).
[[nodiscard]] std::string last_line(const std::filesystem::path& file, std::size_t window = 512);

// `parse(text)` of the file's text; its std::runtime_error becomes an IoError naming the file.
template <class Parse>
auto parse_text_file(const std::filesystem::path& file, const std::string& what, Parse parse) {
  const std::string text = read_text_file(file, what);
  try {
    return parse(text);
  } catch (const std::runtime_error& e) {
    throw IoError(file, e.what());
  }
}

}  // namespace cs::io
