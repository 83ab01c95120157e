// Any bytes as an .stl file (binary through our streaming reader, the rest through assimp):
// meshes that can be rendered, or an IoError.
#include <cs/geom/triangle_mesh.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace {
std::filesystem::path scratch() {
  return std::filesystem::temp_directory_path() / ("cs-stl-fuzz-" + std::to_string(::getpid()) + ".stl");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch();
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    for (const cs::geom::TriangleMesh& m : cs::io::import_meshes(file))
      if (!cs::geom::validate(m).empty() || m.normals.size() != m.positions.size()) std::abort();
  } catch (const cs::io::IoError&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  // A tetrahedron as binary STL (facet normals zero) and as ASCII STL.
  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string binary(80, ' ');
  const std::uint32_t count = 4;
  binary.append(reinterpret_cast<const char*>(&count), 4);
  std::string ascii = "solid t\n";
  for (const auto& f : faces) {
    binary.append(12, '\0');
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (int k : f) {
      binary.append(reinterpret_cast<const char*>(corners[k]), 12);
      ascii += "vertex " + std::to_string(corners[k][0]) + " " + std::to_string(corners[k][1]) + " " +
               std::to_string(corners[k][2]) + "\n";
    }
    binary.append(2, '\0');
    ascii += "endloop\nendfacet\n";
  }
  ascii += "endsolid t\n";
  return {binary, ascii};
}
