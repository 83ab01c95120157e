// Any bytes as an .npy file: an array whose size matches its shape, or an IoError.
#include <cs/io/image_writers.h>
#include <cs/io/io_error.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace {
std::filesystem::path scratch() {
  return std::filesystem::temp_directory_path() / ("cs-npy-fuzz-" + std::to_string(::getpid()) + ".npy");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch();
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const cs::io::NpyArray a = cs::io::read_npy(file);
    std::size_t count = 1;
    for (std::size_t d : a.shape) count *= d;
    if (count != a.data.size()) std::abort();
  } catch (const cs::io::IoError&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  const auto file = scratch();
  cs::io::write_npy(file, 3, 2, 2, std::vector<float>(12, 0.5f));
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(file);
  return {bytes};
}
