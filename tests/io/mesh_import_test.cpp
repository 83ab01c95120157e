#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <gtest/gtest.h>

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
    (void)import_mesh(file);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshImport, ObjQuadsAreTriangulatedWithNormals) {
  const geom::TriangleMesh m = import_mesh(write_cube(test::temp_dir()));
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(geom::validate(m), "");
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  const geom::Bounds b = m.bounds();
  EXPECT_EQ(b.lo, geom::Vec3(0));
  EXPECT_EQ(b.hi, geom::Vec3(1));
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
