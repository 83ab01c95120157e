#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

// A unit cube as six quads, written as OBJ: triangulation must give 12 triangles.
fs::path write_cube(const fs::path& dir) {
  const fs::path file = dir / "cube.obj";
  std::ofstream out(file);
  out << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  return file;
}

std::string error_of(const fs::path& file) {
  try {
    (void)import_meshes(file);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshImport, ObjQuadsAreTriangulatedWithNormals) {
  const auto meshes = import_meshes(write_cube(test::temp_dir()));
  ASSERT_EQ(meshes.size(), 1u);
  const geom::TriangleMesh& m = meshes[0];
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(geom::validate(m), "");
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  const geom::Bounds b = m.bounds();
  EXPECT_EQ(b.lo, geom::Vec3(0));
  EXPECT_EQ(b.hi, geom::Vec3(1));
}

// Loads `text` written to `name` in a fresh folder.
std::vector<geom::TriangleMesh> load(const std::string& name, const std::string& text) {
  const fs::path file = test::temp_dir() / name;
  std::ofstream(file, std::ios::binary) << text;
  return import_meshes(file);
}

std::size_t triangles(const std::vector<geom::TriangleMesh>& meshes) {
  std::size_t n = 0;
  for (const auto& m : meshes) n += m.triangle_count();
  return n;
}

TEST(MeshImport, TheCommonFormatsLoad) {
  EXPECT_EQ(triangles(load("t.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")), 1u);
  std::string binary_ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary_ply.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  binary_ply.push_back(3);
  const std::int32_t face[3] = {0, 1, 2};
  binary_ply.append(reinterpret_cast<const char*>(face), sizeof face);
  EXPECT_EQ(triangles(load("b.ply", binary_ply)), 1u);
  EXPECT_EQ(triangles(load("t.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                      "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n")), 1u);
  std::string binary_stl(80, ' ');
  const std::uint32_t count = 1;
  binary_stl.append(reinterpret_cast<const char*>(&count), 4);
  const float facet[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary_stl.append(reinterpret_cast<const char*>(facet), sizeof facet);
  binary_stl.append(2, '\0');
  EXPECT_EQ(triangles(load("b.stl", binary_stl)), 1u);
  EXPECT_EQ(triangles(load("t.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")), 2u);
}

TEST(MeshImport, ThreeMfAndGlbWrittenByAssimpLoad) {
  // assimp's own exporters write the zipped 3MF and the binary glTF from the OBJ cube.
  const fs::path dir = test::temp_dir();
  Assimp::Importer importer;
  const aiScene* cube = importer.ReadFile(write_cube(dir).string(), aiProcess_Triangulate);
  ASSERT_TRUE(cube);
  Assimp::Exporter exporter;
  for (const auto& [format, name] : {std::pair{"3mf", "cube.3mf"}, {"glb2", "cube.glb"}}) {
    ASSERT_EQ(exporter.Export(cube, format, (dir / name).string()), AI_SUCCESS) << format << exporter.GetErrorString();
    const auto meshes = import_meshes(dir / name);
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.triangle_count();
    EXPECT_EQ(n, 12u) << name;
  }
}

TEST(MeshImport, GltfNodeTransformsAreApplied) {
  // One triangle, placed by its node 10 units along x; data embedded as base64.
  const auto meshes = load("t.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0, "translation": [10, 0, 0]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})");
  ASSERT_EQ(triangles(meshes), 1u);
  const geom::Bounds b = meshes[0].bounds();
  EXPECT_NEAR(b.lo.x, 10.0, 1e-6);
  EXPECT_NEAR(b.hi.x, 11.0, 1e-6);
}

TEST(MeshImport, SeveralObjectsStaySeparate) {
  const auto meshes = load("two.obj", "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
                                       "o second\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 4 5 6\n");
  ASSERT_EQ(meshes.size(), 2u);
  EXPECT_NE(meshes[0].bounds().lo.x, meshes[1].bounds().lo.x);
}

TEST(MeshImport, ComputedNormalsKeepCreasesAndFileNormalsAreKept) {
  // The cube without normals: its edges are 90 degrees, sharper than the 40-degree crease.
  const auto cube = import_meshes(write_cube(test::temp_dir()));
  EXPECT_EQ(cube[0].positions.size(), 24u);
  MeshImportOptions wide;
  wide.crease = core::radians(180);
  const auto smooth = import_meshes(write_cube(test::temp_dir()), wide);
  EXPECT_EQ(smooth[0].positions.size(), 8u);
  // A file's own normals win.
  const auto given = load("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0.6 0 0.8\nf 1//1 2//1 3//1\n");
  for (const glm::vec3& n : given[0].normals) EXPECT_NEAR(n.x, 0.6f, 1e-6f);
}

TEST(MeshImport, ReportsProgressUpToCompletion) {
  // The viewer's progress bar: fractions in [0, 1], never going back, the last one 1.
  std::vector<double> told;
  MeshImportOptions o;
  o.progress = [&](double f) { told.push_back(f); };
  (void)import_meshes(write_cube(test::temp_dir()), o);
  ASSERT_GE(told.size(), 2u);
  EXPECT_TRUE(std::is_sorted(told.begin(), told.end()));
  EXPECT_GE(told.front(), 0.0);
  EXPECT_EQ(told.back(), 1.0);
}

TEST(MeshImport, ErrorsNameTheFileAndTheProblem) {
  const fs::path dir = test::temp_dir();
  EXPECT_NE(error_of(dir / "missing.obj").find("missing.obj: no such file"), std::string::npos);
  std::ofstream(dir / "empty.stl").close();
  EXPECT_NE(error_of(dir / "empty.stl").find("empty.stl: "), std::string::npos);
  std::ofstream(dir / "points.obj") << "v 0 0 0\nv 1 0 0\np 1 2\n";
  EXPECT_NE(error_of(dir / "points.obj").find("points.obj: "), std::string::npos);
  std::ofstream(dir / "garbage.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 99999999\n";
  EXPECT_NE(error_of(dir / "garbage.ply").find("garbage.ply: "), std::string::npos);
  EXPECT_NE(error_of(dir).find("is a directory"), std::string::npos);
}

TEST(MeshImport, TruncatedBinaryStlIsAnError) {
  const fs::path dir = test::temp_dir();
  // Binary STL: 80-byte header, a count of 1000 triangles, but data for one.
  std::ofstream out(dir / "cut.stl", std::ios::binary);
  const std::string header(80, 'x');
  out.write(header.data(), 80);
  const std::uint32_t count = 1000;
  out.write(reinterpret_cast<const char*>(&count), 4);
  const float tri[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  out.write(reinterpret_cast<const char*>(tri), sizeof tri);
  out.write("\0\0", 2);
  out.close();
  EXPECT_NE(error_of(dir / "cut.stl").find("cut.stl: "), std::string::npos);
}

}  // namespace
}  // namespace cs::io
