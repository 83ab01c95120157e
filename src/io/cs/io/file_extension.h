#pragma once
// File formats are chosen by extension, compared without case (".STL" is ".stl").
#include <cctype>
#include <filesystem>
#include <string>

namespace cs::io {

[[nodiscard]] inline std::string lower_extension(const std::filesystem::path& file) {
  std::string e = file.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace cs::io
