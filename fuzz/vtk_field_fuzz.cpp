// Any bytes as a VTK legacy file: a grid field whose samples match its dimensions, or an
// IoError; never a crash, a hang or an allocation the file's size does not justify.
#include <cs/io/io_error.h>
#include <cs/io/vtk_field.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace {
std::filesystem::path scratch() {
  return std::filesystem::temp_directory_path() / ("cs-vtk-fuzz-" + std::to_string(::getpid()) + ".vtk");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch();
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const cs::flow::GridField g = cs::io::read_vtk_structured_points(file);
    (void)g.at(g.domain().centre(), 0);
  } catch (const cs::io::IoError&) {
  } catch (const std::invalid_argument&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  std::string ascii = "# vtk DataFile Version 3.0\nseed\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                      "ORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) ascii += "1 0 0\n";
  ascii += "SCALARS mask unsigned_char 1\nLOOKUP_TABLE default\n1 1 1 1 1 1 1 0\n";
  std::string binary = "# vtk DataFile Version 3.0\nseed\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                       "POINT_DATA 8\nVECTORS U float\n";
  for (int i = 0; i < 8; ++i) binary += std::string("\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00", 12);
  return {ascii, binary};
}
