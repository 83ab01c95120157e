#pragma once
// File formats are chosen by extension, compared without case (".STL" is ".stl").
#include <boost/algorithm/string/case_conv.hpp>
#include <filesystem>
#include <string>

namespace cs::io {

[[nodiscard]] inline std::string lower_extension(const std::filesystem::path& file) {
  return boost::algorithm::to_lower_copy(file.extension().string());
}

}  // namespace cs::io
