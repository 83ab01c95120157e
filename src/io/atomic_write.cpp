#include "cs/io/atomic_write.h"

#include <unistd.h>

#include <fstream>
#include <random>

#include "cs/io/io_error.h"

namespace cs::io {
namespace fs = std::filesystem;

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IoError(target, "directory does not exist");
  if (fs::is_directory(target, ec)) throw IoError(target, "is a directory");
  if (::access(dir.c_str(), W_OK) != 0) throw IoError(target, "directory is not writable");
  std::random_device rd;
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
  try {
    write(tmp);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(target, "cannot be replaced: " + ec.message());
  }
}

void write_text_atomically(const fs::path& target, const std::string& text, const std::string& what) {
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp);
    out << text;
    if (!out.flush()) throw IoError(target, "cannot write " + what);
  });
}

void ensure_not_same_file(const fs::path& output, const fs::path& input) {
  std::error_code ec;
  if (fs::exists(output, ec) && fs::exists(input, ec) && fs::equivalent(output, input, ec))
    throw IoError(output, "is an input file; refusing to overwrite it");
}

}  // namespace cs::io
