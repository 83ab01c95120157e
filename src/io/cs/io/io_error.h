#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>

namespace cs::io {

// A file could not be read or written; what() is one line naming the file and the problem.
class IoError : public std::runtime_error {
 public:
  IoError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem) {}
};

}  // namespace cs::io
