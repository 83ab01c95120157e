// check_ply on small PLYs written here (ASCII, binary in both byte orders): good files pass,
// each hostile one is refused with its one line, naming the file.
#include <cs/io/io_error.h>
#include <cs/io/ply_check.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

fs::path write_file(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

// "ply", the format line, a comment, `elements` (element and property lines), "end_header".
std::string header(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\ncomment written by ply_check_test\n" + elements + "end_header\n";
}

// Binary records in either byte order.
struct Records {
  bool big_endian = false;
  std::string bytes;

  template <class T>
  Records& put(T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof b);
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof b);
    bytes.append(b, sizeof b);
    return *this;
  }
  // A face's corners: a uchar count and int indices.
  Records& face(std::initializer_list<std::int32_t> corners) {
    put(static_cast<std::uint8_t>(corners.size()));
    for (std::int32_t c : corners) put(c);
    return *this;
  }
};

std::string binary_format(bool big_endian) { return big_endian ? "binary_big_endian" : "binary_little_endian"; }

// Positions only; `faces` triangles, uchar count, int indices.
std::string vertices_and_faces(std::uint64_t vertices, std::uint64_t faces) {
  return "element vertex " + std::to_string(vertices) + "\nproperty float x\nproperty float y\nproperty float z\n" +
         "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n";
}

// Three vertices at the corners of the unit triangle.
Records three_vertices(bool big_endian) {
  Records r{big_endian, {}};
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) r.put(v);
  return r;
}

std::string error_of(const fs::path& file, const ReadPolicy& policy = {}) {
  try {
    check_ply(file, policy);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

void expect_refused(const fs::path& file, const std::string& expected, const ReadPolicy& policy = {}) {
  const std::string message = error_of(file, policy);
  EXPECT_NE(message.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << message;
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
}

// Normals and uchar colours on the vertices, a triangle and a quad, a second list (texture
// coordinates) on the faces, an element assimp does not know, and bytes after the records.
const std::string kRichElements =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property uchar red\nproperty uchar green\nproperty uchar blue\n"
    "element face 2\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
    "element edge 1\nproperty int vertex1\nproperty int vertex2\n";

TEST(PlyCheck, GoodBinaryFilesPass) {
  const fs::path dir = test::temp_dir();
  for (const bool big : {false, true}) {
    SCOPED_TRACE(binary_format(big));
    Records r{big, {}};
    const float corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& c : corners) {
      r.put(c[0]).put(c[1]).put(0.f).put(0.f).put(0.f).put(1.f);
      r.put(std::uint8_t{255}).put(std::uint8_t{128}).put(std::uint8_t{0});
    }
    r.face({0, 1, 2}).put(std::uint8_t{6});
    for (float t : {0.f, 0.f, 1.f, 0.f, 1.f, 1.f}) r.put(t);
    r.face({0, 1, 2, 3}).put(std::uint8_t{0});
    r.put(std::int32_t{0}).put(std::int32_t{1});
    const fs::path file =
        write_file(dir / (binary_format(big) + ".ply"), header(binary_format(big), kRichElements) + r.bytes + "trailing bytes");
    EXPECT_EQ(error_of(file), "no error");
  }
}

TEST(PlyCheck, GoodAsciiFilePasses) {
  const fs::path dir = test::temp_dir();
  // A record spread over two lines, another with tabs and CRLF: tokens are what count.
  const std::string records =
      "0 0 0 0 0 1 255 128 0\n1 0 0\n0 0 1 255 128 0\r\n1\t1 0 0 0 1 255 128 0\n0 1 0 0 0 1 255 128 0\n"
      "3 0 1 2 6 0 0 1 0 1 1\n4 0 1 2 3 0\n0 1\nanything after the records\n";
  const fs::path file = write_file(dir / "ascii.ply", header("ascii", kRichElements) + records);
  EXPECT_EQ(error_of(file), "no error");
  // Values as writers spell them: signs, exponents, an underflow to 0.
  const fs::path spelled = write_file(dir / "spelled.ply", header("ascii", vertices_and_faces(3, 1)) +
                                                               "+1.5 -2e3 1e-999\n.5 5. -0\n1E+2 0x0 3\n3 0 1 2\n");
  EXPECT_NE(error_of(spelled).find("vertex 2: '0x0' is not a number"), std::string::npos) << error_of(spelled);
  write_file(spelled, header("ascii", vertices_and_faces(3, 1)) + "+1.5 -2e3 1e-999\n.5 5. -0\n1E+2 0 3\n3 0 1 2");
  EXPECT_EQ(error_of(spelled), "no error");  // no line end after the last value
}

TEST(PlyCheck, OtherFilesAreLeftAlone) {
  const fs::path dir = test::temp_dir();
  EXPECT_EQ(error_of(write_file(dir / "mesh.obj", "v 0 0 0\n")), "no error");
  EXPECT_EQ(error_of(write_file(dir / "empty.ply", "")), "no error");
  expect_refused(dir / "missing.ply", "cannot open it");
  // assimp reads an upper-case magic too: such a file is refused, not passed on unchecked.
  expect_refused(write_file(dir / "upper.ply", "PLY\nformat ascii 1.0\nelement vertex 0\nend_header\n"),
                 "the first line begins 'PLY', not 'ply' (lower case)");
  expect_refused(write_file(dir / "mixed.ply", "Ply\nformat ascii 1.0\nelement vertex 0\nend_header\n"), "begins 'Ply'");
}

TEST(PlyCheck, HeaderFaultsAreNamed) {
  const fs::path dir = test::temp_dir();
  const std::string vertex = "element vertex 1\nproperty float x\n";
  const struct {
    std::string name, text, expected;
  } cases[] = {
      {"first_line", "plywood\nformat ascii 1.0\nend_header\n", "PLY header: the first line is 'plywood', not 'ply'"},
      {"no_end", "ply\nformat ascii 1.0\n" + vertex + "0\n", "PLY header: no 'end_header' line"},
      {"no_end_64k", "ply\nformat ascii 1.0\n" + vertex + std::string(70'000, '\n') + "end_header\n0\n",
       "PLY header: no 'end_header' line in its first 64 KiB"},
      {"no_format", "ply\n" + vertex + "end_header\n0\n", "PLY header: no 'format' line before 'end_header'"},
      {"format", header("binary_middle_endian", vertex), "PLY header: unknown format 'binary_middle_endian'"},
      {"type", header("ascii", "element vertex 1\nproperty flaot x\n"),
       "PLY header: element 'vertex' property 'x' has unknown type 'flaot'"},
      {"item_type", header("ascii", "element face 1\nproperty list uchar integer vertex_indices\n"),
       "PLY header: element 'face' property 'vertex_indices' has unknown type 'integer'"},
      {"property_line", header("ascii", "element vertex 1\nproperty float\n"),
       "PLY header: line 'property float' is not 'property <type> <name>'"},
      {"orphan_property", header("ascii", "property float x\n" + vertex),
       "PLY header: property line 'property float x' comes before any element"},
      {"negative_count", header("ascii", "element vertex -5\nproperty float x\n"),
       "PLY header: element 'vertex' has count '-5'"},
      {"word_count", header("ascii", "element vertex many\nproperty float x\n"),
       "PLY header: element 'vertex' has count 'many'"},
      {"huge_count", header("ascii", "element vertex 99999999999999999999999\nproperty float x\n"),
       "PLY header: element 'vertex' has count '99999999999999999999999'"},
      {"float_count_type", header("ascii", "element face 1\nproperty list float int vertex_indices\n"),
       "PLY header: element 'face' list 'vertex_indices' has count type 'float'; a list's count must be an integer type"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    expect_refused(write_file(dir / (c.name + ".ply"), c.text), c.expected);
  }
}

TEST(PlyCheck, CountsTheFileCannotHoldAreRefused) {
  const fs::path dir = test::temp_dir();
  // A billion vertices in a 200-byte file: refused before anything is read or allocated, and
  // as a short file (which it is), not as one over the budget.
  std::string text =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n";
  ASSERT_LT(text.size(), 200u);
  const std::size_t records = 200 - text.size();
  text.resize(200, '\0');
  const fs::path billion = write_file(dir / "billion.ply", text);
  expect_refused(billion, "PLY header claims 1000000000 vertices; the file has room for " + std::to_string(records / 12));

  // Vertices that fit leave too little for the faces: each needs at least its count's byte.
  const fs::path faces = write_file(dir / "faces.ply", header("binary_big_endian", vertices_and_faces(3, 5)) +
                                                           three_vertices(true).bytes + std::string("\3\0\0", 3));
  expect_refused(faces, "PLY header claims 5 faces; the file has room for 3");

  // ASCII: at least 2 bytes a value ("0 "), a list at least its count.
  const fs::path ascii = write_file(dir / "ascii.ply", header("ascii", vertices_and_faces(3, 1'000'000)) +
                                                           "0 0 0 1 0 0 0 1 0\n3 0 1 2\n");
  expect_refused(ascii, "PLY header claims 1000000 faces; the file has room for 4");
  const fs::path edges =
      write_file(dir / "edges.ply", header("ascii", "element edge 7\nproperty int a\nproperty int b\n") + "0 1\n");
  expect_refused(edges, "PLY header claims 7 'edge' elements; the file has room for 1");
}

TEST(PlyCheck, CountsOverTheMemoryBudgetAreRefused) {
  const fs::path dir = test::temp_dir();
  // 100 million vertices that the file has room for (a sparse 1.2 GB file: nothing is
  // written, and nothing is read: the budget is checked before the walk).
  const fs::path file = dir / "big.ply";
  const std::string text = header("binary_little_endian", vertices_and_faces(100'000'000, 0));
  write_file(file, text);
  fs::resize_file(file, text.size() + std::uintmax_t{12} * 100'000'000);
  ReadPolicy policy;
  policy.memory_budget = std::size_t{1} << 20;
  // 12 bytes a vertex (3 floats): 1.2e9 bytes, 1.1 GiB.
  expect_refused(file,
                 "PLY header's 100000000 vertices needs 1.1 GiB, over the memory budget of 1.0 MiB (--memory-budget)",
                 policy);
  fs::remove(file);
}

TEST(PlyCheck, BinaryThatEndsEarlyIsRefused) {
  const fs::path dir = test::temp_dir();
  for (const bool big : {false, true}) {
    SCOPED_TRACE(binary_format(big));
    Records r = three_vertices(big);
    r.face({0, 1, 2}).face({2, 1, 0});
    r.bytes += std::string("\3\0\0\0\0", 5);  // the third face: its count and one byte more
    const fs::path file = write_file(dir / "short.ply", header(binary_format(big), vertices_and_faces(3, 3)) + r.bytes);
    expect_refused(file, "binary PLY ends after 2 of its 3 faces");

    // A list other than the corners is read past by its count: it too must be there.
    Records t = three_vertices(big);
    t.face({0, 1, 2}).put(std::uint8_t{200}).put(1.f);
    const fs::path texcoords = write_file(
        dir / "texcoords.ply", header(binary_format(big), vertices_and_faces(3, 1) + "property list uchar float texcoord\n") +
                                   t.bytes);
    expect_refused(texcoords, "binary PLY ends after 0 of its 1 face");
  }
}

TEST(PlyCheck, BinaryListCountsAreChecked) {
  const fs::path dir = test::temp_dir();
  for (const bool big : {false, true}) {
    SCOPED_TRACE(binary_format(big));
    // A signed count that is negative.
    Records r = three_vertices(big);
    r.face({0, 1, 2}).put(std::int8_t{-3});
    r.bytes += std::string(64, '\0');
    const std::string signed_faces = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 2\nproperty list char int vertex_indices\n";
    const fs::path negative =
        write_file(dir / "negative.ply", header(binary_format(big), signed_faces) + r.bytes);
    expect_refused(negative, "face 1: list 'vertex_indices' has count -3");

    // More corners than any polygon has; the rest of the file would hold them.
    Records b = three_vertices(big);
    b.put(std::int32_t{3}).put(std::int32_t{0}).put(std::int32_t{1}).put(std::int32_t{2}).put(std::int32_t{5000});
    b.bytes += std::string(5000 * 4, '\0');
    const std::string int_faces = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                  "element face 2\nproperty list int int vertex_indices\n";
    const fs::path absurd = write_file(dir / "absurd.ply", header(binary_format(big), int_faces) + b.bytes);
    expect_refused(absurd, "face 1: list 'vertex_indices' has count 5000 (over the 1000 corners a face may have)");
  }
}

TEST(PlyCheck, CornersMustNameTheFilesVertices) {
  const fs::path dir = test::temp_dir();
  for (const bool big : {false, true}) {
    SCOPED_TRACE(binary_format(big));
    Records r = three_vertices(big);
    r.face({0, 1, 2}).face({0, 2000000, 1});
    const fs::path far = write_file(dir / "far.ply", header(binary_format(big), vertices_and_faces(3, 2)) + r.bytes);
    expect_refused(far, "face 1 names vertex 2000000, the file has 3");

    Records n = three_vertices(big);
    n.face({0, 1, 2}).face({0, -4, 1});
    const fs::path negative = write_file(dir / "neg.ply", header(binary_format(big), vertices_and_faces(3, 2)) + n.bytes);
    expect_refused(negative, "face 1 names vertex -4, the file has 3");

    // The last vertex is fine, one past it is not (unsigned indices: the same rule).
    Records e = three_vertices(big);
    e.put(std::uint8_t{3}).put(std::uint32_t{0}).put(std::uint32_t{1}).put(std::uint32_t{2});
    e.put(std::uint8_t{3}).put(std::uint32_t{0}).put(std::uint32_t{2}).put(std::uint32_t{3});
    const std::string uint_faces = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                   "element face 2\nproperty list uchar uint vertex_index\n";
    const fs::path edge = write_file(dir / "edge.ply", header(binary_format(big), uint_faces) + e.bytes);
    expect_refused(edge, "face 1 names vertex 3, the file has 3");
  }
  const std::string ascii = header("ascii", vertices_and_faces(3, 2)) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expect_refused(write_file(dir / "far_ascii.ply", ascii + "3 0 2000000 1\n"), "face 1 names vertex 2000000, the file has 3");
  expect_refused(write_file(dir / "neg_ascii.ply", ascii + "3 0 -4 1\n"), "face 1 names vertex -4, the file has 3");
  expect_refused(write_file(dir / "edge_ascii.ply", ascii + "3 0 2 3\n"), "face 1 names vertex 3, the file has 3");
  EXPECT_EQ(error_of(write_file(dir / "last_ascii.ply", ascii + "3 0 2 1\n")), "no error");
}

TEST(PlyCheck, AsciiFaultsAreNamed) {
  const fs::path dir = test::temp_dir();
  const std::string three = "0 0 0\n1 0 0\n0 1 0\n";
  const std::string head = header("ascii", vertices_and_faces(3, 3));
  expect_refused(write_file(dir / "short.ply", head + three + "3 0 1 2\n3 2 1 0\n3 0 1\n"),
                 "ASCII PLY ends after 2 of its 3 faces");
  expect_refused(write_file(dir / "word.ply", head + three + "3 0 1 2\n3 2 1 0\n3 0 abc 2\n"),
                 "face 2: 'abc' is not a number");
  expect_refused(write_file(dir / "suffix.ply", head + three + "3 0 1 2\n3 2 1 0\n3 0 1 2x\n"),
                 "face 2: '2x' is not a number");
  expect_refused(write_file(dir / "long.ply", head + three + "3 0 1 2\n3 2 1 0\n3 0 1 " + std::string(5000, '1') + "\n"),
                 "face 2: '1111111111111111111111111111111111111111...' is not a number");
  expect_refused(write_file(dir / "negative_count.ply", head + three + "3 0 1 2\n-3 2 1 0\n3 0 1 2\n"),
                 "face 1: list 'vertex_indices' has count -3");
  expect_refused(write_file(dir / "fraction_count.ply", head + three + "3 0 1 2\n2.5 2 1 0\n3 0 1 2\n"),
                 "face 1: list 'vertex_indices' has count 2.5");
  expect_refused(write_file(dir / "absurd_count.ply", head + three + "3 0 1 2\n5000 2 1 0\n3 0 1 2\n"),
                 "face 1: list 'vertex_indices' has count 5000");
}

TEST(PlyCheck, NonFiniteCoordinatesAreRefused) {
  const fs::path dir = test::temp_dir();
  const std::string head = header("ascii", vertices_and_faces(6, 0));
  const std::string five = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n";
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "-1e999", "NaN", "infinity"}) {
    SCOPED_TRACE(bad);
    expect_refused(write_file(dir / "bad.ply", head + five + "0 " + bad + " 0\n"), "vertex 5 has a non-finite coordinate (y = ");
  }
  EXPECT_EQ(error_of(write_file(dir / "fine.ply", head + five + "0 1e308 -1e-999\n")), "no error");

  for (const bool big : {false, true}) {
    SCOPED_TRACE(binary_format(big));
    Records r = three_vertices(big);
    r.put(0.f).put(0.f).put(std::numeric_limits<float>::quiet_NaN());
    const std::string doubles = "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n";
    const fs::path file = write_file(dir / "nan.ply", header(binary_format(big), vertices_and_faces(4, 0)) + r.bytes);
    expect_refused(file, "vertex 3 has a non-finite coordinate (z = nan)");
    Records d{big, {}};
    for (int k = 0; k < 9; ++k) d.put(0.0);
    d.put(std::numeric_limits<double>::infinity()).put(0.0).put(0.0);
    const fs::path dfile = write_file(dir / "inf.ply", header(binary_format(big), doubles) + d.bytes);
    expect_refused(dfile, "vertex 3 has a non-finite coordinate (x = inf)");
  }
}

}  // namespace
}  // namespace cs::io
