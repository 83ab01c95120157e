// VTK legacy STRUCTURED_POINTS fields: files written here (ASCII and big-endian BINARY),
// broken ones, and the motorbike case of ../shared/data when it is there.
#include <cs/io/io_error.h>
#include <cs/io/field_file.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "support/temp_dir.h"
#include "support/require.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

const char* kHeader = "# vtk DataFile Version 3.0\ntest field\n";

// v(x, y, z) = (y, -x, 1) on a 3 x 2 x 2 grid at origin (1, 2, 3), spacing (0.5, 1, 2).
std::string ascii_field(bool with_mask) {
  std::string s = std::string(kHeader) + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\nORIGIN 1 2 3\n"
                  "SPACING 0.5 1 2\nPOINT_DATA 12\nVECTORS U float\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) s += std::to_string(2 + j) + " " + std::to_string(-(1 + 0.5 * i)) + " 1\n";
  if (with_mask) s += "SCALARS mask unsigned_char 1\nLOOKUP_TABLE default\n1 1 1 1 1 1 1 1 1 1 1 0\n";
  return s;
}

void put_big_endian_float(std::string& s, float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, 4);
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((b >> (8 * i)) & 0xFF));
}

flow::GridField read_vtk_structured_points(const fs::path& f) { return grid_vector_field(read_vtk_legacy_grid(f), f); }

fs::path write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
  return dir / name;
}

TEST(VtkField, AsciiAndBinaryGiveTheSameTrilinearField) {
  const fs::path dir = test::temp_dir();
  std::string binary = std::string(kHeader) + "BINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 3 2 2\nORIGIN 1 2 3\n"
                       "SPACING 0.5 1 2\nPOINT_DATA 12\nVECTORS U float\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        put_big_endian_float(binary, static_cast<float>(2 + j));
        put_big_endian_float(binary, static_cast<float>(-(1 + 0.5 * i)));
        put_big_endian_float(binary, 1.0f);
      }
  for (const fs::path& f : {write(dir, "a.vtk", ascii_field(false)), write(dir, "b.vtk", binary)}) {
    const flow::GridField g = read_vtk_structured_points(f);
    EXPECT_NEAR(g.domain().hi.x, 2.0, 1e-12);
    EXPECT_NEAR(g.domain().hi.z, 5.0, 1e-12);
    const flow::Vec3 p{1.7, 2.4, 4.1};
    const auto v = g.at(p, 0);
    ASSERT_TRUE(v) << f;
    EXPECT_LT(glm::length(*v - flow::Vec3{p.y, -p.x, 1}), 1e-6) << f;  // linear: exact
  }
  // The mask's zero corner takes out its cell.
  const flow::GridField masked = read_vtk_structured_points(write(dir, "m.vtk", ascii_field(true)));
  EXPECT_FALSE(masked.at({1.9, 2.9, 4.9}, 0));
  EXPECT_TRUE(masked.at({1.1, 2.1, 3.1}, 0));
}

TEST(VtkField, BrokenFilesAreNamed) {
  const fs::path dir = test::temp_dir();
  const auto error_of = [&](const std::string& name, const std::string& bytes) {
    try {
      (void)read_vtk_structured_points(write(dir, name, bytes));
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string good = ascii_field(false);
  EXPECT_NE(error_of("short.vtk", good.substr(0, good.size() - 20)).find("ends early"), std::string::npos);
  EXPECT_NE(error_of("text.vtk", "hello\n").find("not a VTK legacy file"), std::string::npos);
  EXPECT_NE(error_of("grid.vtk", std::string(kHeader) + "ASCII\nDATASET UNSTRUCTURED_GRID\n").find("not a grid this reader knows"),
            std::string::npos);
  std::string nan = good;
  nan.replace(nan.find("VECTORS U float\n") + 16, 1, "nan");
  EXPECT_NE(error_of("nan.vtk", nan).find("is not finite at point 0"), std::string::npos);
  std::string wrong = good;
  wrong.replace(wrong.find("POINT_DATA 12"), 13, "POINT_DATA 13");
  EXPECT_NE(error_of("count.vtk", wrong).find("does not match"), std::string::npos);
  std::string binary_short = std::string(kHeader) + "BINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                             "POINT_DATA 8\nVECTORS U float\n" + std::string(40, '\0');
  EXPECT_NE(error_of("cut.vtk", binary_short).find("truncated"), std::string::npos);
  EXPECT_NE(error_of("zero.vtk", std::string(kHeader) + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 0 2 2\n")
                .find("DIMENSIONS"),
            std::string::npos);
  for (const std::string& e : {error_of("short2.vtk", good.substr(0, 30))}) EXPECT_NE(e.find("short2.vtk"), std::string::npos);
}

TEST(VtkField, TheMotorbikeCaseMatchesItsReadme) {
  const fs::path file = fs::path(CS_SOURCE_DIR) / "../shared/data/motorbike/U_near_128x51x51.vtk";
  if (!fs::exists(file)) CS_SKIP_OR_FAIL_IN_CI(file << " is not here");
  const flow::GridField g = read_vtk_structured_points(file);
  EXPECT_NEAR(g.domain().lo.x, -0.6, 1e-6);
  EXPECT_NEAR(g.domain().hi.x, 3.464, 1e-5);
  EXPECT_NEAR(g.domain().hi.z, 1.6, 1e-5);
  // The README: fluid speed up to 27.4 m/s; inlet 20 m/s in +x far upstream.
  const auto inlet = g.at({-0.55, 0.0, 1.4}, 0);
  ASSERT_TRUE(inlet);
  EXPECT_NEAR(inlet->x, 20.0, 2.0);
  // Inside the rider's body (masked) there is no field.
  int masked = 0;
  for (double z = 0.02; z < 1.35; z += 0.05) masked += !g.at({0.6, 0.0, z}, 0).has_value();
  EXPECT_GT(masked, 3);
}

}  // namespace
}  // namespace cs::io
