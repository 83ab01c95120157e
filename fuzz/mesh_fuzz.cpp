// Any bytes as a mesh file of a format assimp reads (the first byte picks OBJ, OFF, glTF,
// ASCII STL or 3MF) through cycleshade's import: assimp in its child process, the arrays back
// through the pipe, welding and normals here. Meshes that can be rendered, or an IoError;
// a crash or a hang of assimp must come back as an IoError, never reach this process.
#include <cs/geom/triangle_mesh.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzz_target.h"

namespace {
constexpr std::array<const char*, 5> kExtensions{".obj", ".off", ".gltf", ".stl", ".3mf"};
std::string with_format(std::size_t format, const std::string& bytes) { return std::string(1, static_cast<char>(format)) + bytes; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto file = std::filesystem::temp_directory_path() /
                    ("cs-mesh-fuzz-" + std::to_string(::getpid()) + kExtensions[data[0] % kExtensions.size()]);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  cs::io::MeshImportOptions options;
  options.policy.memory_budget = std::size_t{256} << 20;
  try {
    for (const cs::geom::TriangleMesh& m : cs::io::import_meshes(file, options))
      if (!cs::geom::validate(m).empty() || m.normals.size() != m.positions.size()) std::abort();
  } catch (const cs::io::IoError&) {
  }
  std::filesystem::remove(file);
  return 0;
}

std::vector<std::string> fuzz_seeds() {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  // A triangle whose buffer is inline (a data: URI), so the seed needs no second file.
  const std::string gltf =
      R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
      R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
  const std::string stl =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  return {with_format(0, obj), with_format(1, off), with_format(2, gltf), with_format(3, stl)};
}
