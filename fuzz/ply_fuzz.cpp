// Any bytes as a PLY file through the pre-check (io::check_ply, our own walk of the file that
// stands between assimp and a hostile PLY): passes, or one IoError; never a crash, a hang or
// an allocation the file's size does not justify. A file it passes is then read by assimp
// (in its child): that must give meshes that can be rendered, or an IoError.
#include <cs/geom/triangle_mesh.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <cs/io/ply_check.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = std::filesystem::temp_directory_path() / ("cs-ply-fuzz-" + std::to_string(::getpid()) + ".ply");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  cs::io::ReadPolicy policy;
  policy.memory_budget = std::size_t{256} << 20;
  bool passed = false;
  try {
    cs::io::check_ply(file, policy);
    passed = true;
  } catch (const cs::io::IoError&) {
  }
  // assimp on a few of the files the check passes (each read forks: keep the rate up).
  if (passed && size % 8 == 0) {
    cs::io::MeshImportOptions options;
    options.policy = policy;
    try {
      for (const cs::geom::TriangleMesh& m : cs::io::import_meshes(file, options))
        if (!cs::geom::validate(m).empty()) std::abort();
    } catch (const cs::io::IoError&) {
    }
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  const std::string vertices = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 2\nproperty list uchar int vertex_indices\n";
  std::string ascii = "ply\nformat ascii 1.0\n" + vertices + faces + "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  std::string binary = "ply\nformat binary_little_endian 1.0\n" + vertices + faces + "end_header\n";
  const float p[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  binary.append(reinterpret_cast<const char*>(p), sizeof p);
  const std::int32_t f[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& face : f) {
    binary += '\3';
    binary.append(reinterpret_cast<const char*>(face), sizeof face);
  }
  std::string quad = "ply\nformat ascii 1.0\n" + vertices +
                     "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                     "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n4 0 1 2 3\n";
  return {ascii, binary, quad};
}
