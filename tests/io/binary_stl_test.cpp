// The streaming binary STL reader against assimp's reader followed by geom::weld_vertices
// (what import_meshes did before it): the same welded mesh, bit for bit; and its messages.
#include <cs/geom/smooth_normals.h>
#include <cs/geom/triangle_mesh.h>
#include <cs/io/binary_stl.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <gtest/gtest.h>

#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

#include "support/require.h"
#include "support/temp_dir.h"

namespace cs::io {
namespace {
namespace fs = std::filesystem;

using Facet = std::array<glm::vec3, 3>;

// A binary STL of `facets` (facet normals zero), with `header` as its 80 bytes of text.
fs::path write_binary_stl(const fs::path& file, const std::vector<Facet>& facets, const std::string& header = "") {
  std::ofstream out(file, std::ios::binary);
  std::string text = header;
  text.resize(80, ' ');
  out.write(text.data(), 80);
  const auto count = static_cast<std::uint32_t>(facets.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const Facet& f : facets) {
    const float zero[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(zero), 12);
    for (const glm::vec3& p : f) out.write(reinterpret_cast<const char*>(&p), 12);
    out.write("\0\0", 2);
  }
  return file;
}

// The unit cube's 12 facets, outward.
std::vector<Facet> cube() {
  const glm::vec3 v[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<Facet> out;
  for (const auto& q : quads) {
    out.push_back({v[q[0]], v[q[1]], v[q[2]]});
    out.push_back({v[q[0]], v[q[2]], v[q[3]]});
  }
  return out;
}

// assimp's reading of the file, every facet's corners, welded by geom::weld_vertices.
geom::TriangleMesh assimp_welded(const fs::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  EXPECT_TRUE(scene && scene->mNumMeshes == 1) << importer.GetErrorString();
  geom::TriangleMesh mesh;
  if (!scene || scene->mNumMeshes != 1) return mesh;
  const aiMesh& m = *scene->mMeshes[0];
  for (unsigned v = 0; v < m.mNumVertices; ++v) mesh.positions.emplace_back(m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z);
  for (unsigned f = 0; f < m.mNumFaces; ++f)
    for (unsigned k = 0; k < m.mFaces[f].mNumIndices; ++k) mesh.indices.push_back(m.mFaces[f].mIndices[k]);
  geom::weld_vertices(mesh);
  return mesh;
}

std::string error_of(const fs::path& file) {
  try {
    if (const auto n = binary_stl_triangles(file)) (void)read_binary_stl(file, *n);
  } catch (const IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BinaryStl, IsTheMeshAssimpGivesWeldedOnTheOcctParts) {
  const fs::path dir = "/usr/share/opencascade/data/stl";
  if (!fs::exists(dir)) CS_SKIP_OR_FAIL_IN_CI("no occt-misc data in " << dir);
  int binary = 0;
  for (const char* name : {"TR12J_OCC.stl", "TR12J_OCC64K.stl", "head.stl"}) {
    SCOPED_TRACE(name);
    const auto triangles = binary_stl_triangles(dir / name);
    ASSERT_TRUE(triangles.has_value());
    const BinaryStl ours = read_binary_stl(dir / name, *triangles);
    const geom::TriangleMesh theirs = assimp_welded(dir / name);
    EXPECT_EQ(ours.degenerate, 0u);  // (assimp keeps degenerate facets: the comparison needs none)
    EXPECT_EQ(ours.mesh.triangle_count(), *triangles);
    EXPECT_LT(ours.mesh.positions.size(), 3 * ours.mesh.triangle_count());  // welded at all
    EXPECT_TRUE(ours.mesh.positions == theirs.positions);
    EXPECT_TRUE(ours.mesh.indices == theirs.indices);
    ++binary;
  }
  EXPECT_EQ(binary, 3);
}

TEST(BinaryStl, AHeaderThatStartsWithSolidIsStillBinaryWhenTheSizeSaysSo) {
  const fs::path dir = test::temp_dir();
  const fs::path file = write_binary_stl(dir / "solid.stl", cube(), "solid cube, binary as many exporters write it");
  ASSERT_EQ(binary_stl_triangles(file), std::optional<std::uint32_t>(12));
  const BinaryStl stl = read_binary_stl(file, 12);
  EXPECT_EQ(stl.mesh.positions.size(), 8u);
  EXPECT_EQ(stl.mesh.triangle_count(), 12u);
  std::ofstream(dir / "ascii.stl") << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                      "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(binary_stl_triangles(dir / "ascii.stl"), std::nullopt);
}

TEST(BinaryStl, ImportGivesTheCubeItsCreasesAsTheAsciiPathDoes) {
  const fs::path dir = test::temp_dir();
  const auto binary = import_meshes(write_binary_stl(dir / "cube.stl", cube()));
  std::ofstream ascii(dir / "cube-ascii.stl");
  ascii << "solid cube\n";
  for (const Facet& f : cube()) {
    ascii << "facet normal 0 0 0\nouter loop\n";
    for (const glm::vec3& p : f) ascii << "vertex " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    ascii << "endloop\nendfacet\n";
  }
  ascii << "endsolid cube\n";
  ascii.close();
  const auto through_assimp = import_meshes(dir / "cube-ascii.stl");
  ASSERT_EQ(binary.size(), 1u);
  ASSERT_EQ(through_assimp.size(), 1u);
  EXPECT_EQ(binary[0].positions.size(), 24u);  // every corner of the cube has three sharp faces
  EXPECT_TRUE(binary[0].positions == through_assimp[0].positions);
  EXPECT_TRUE(binary[0].normals == through_assimp[0].normals);
  EXPECT_TRUE(binary[0].indices == through_assimp[0].indices);
}

TEST(BinaryStl, DegenerateFacetsAreLeftOutAndCounted) {
  std::vector<Facet> facets = cube();
  facets.insert(facets.begin() + 3, Facet{glm::vec3(0), glm::vec3(1, 1, 1), glm::vec3(2, 2, 2)});  // collinear
  facets.push_back(Facet{glm::vec3(5), glm::vec3(5), glm::vec3(6)});                            // repeated corner
  const fs::path file = write_binary_stl(test::temp_dir() / "degenerate.stl", facets);
  const BinaryStl stl = read_binary_stl(file, *binary_stl_triangles(file));
  EXPECT_EQ(stl.degenerate, 2u);
  EXPECT_EQ(stl.mesh.triangle_count(), 12u);
  EXPECT_EQ(stl.mesh.positions.size(), 8u);  // the degenerate facets' corners are not kept
}

TEST(BinaryStl, SaysWhatIsWrongInTheFilesTerms) {
  const fs::path dir = test::temp_dir();
  {  // a header claiming 1000 facets over one facet's bytes
    write_binary_stl(dir / "cut.stl", {cube()[0]});
    std::fstream f(dir / "cut.stl", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(80);
    const std::uint32_t claimed = 1000;
    f.write(reinterpret_cast<const char*>(&claimed), 4);
  }
  EXPECT_EQ(error_of(dir / "cut.stl"),
            (dir / "cut.stl").string() + ": binary STL header claims 1000 triangles; the file has room for 1 (it ends early)");
  write_binary_stl(dir / "long.stl", cube());
  std::ofstream(dir / "long.stl", std::ios::app | std::ios::binary) << "extra";
  EXPECT_EQ(error_of(dir / "long.stl"), (dir / "long.stl").string() +
                                            ": binary STL header claims 12 triangles; the file has room for 12 (it has "
                                            "bytes after them)");
  // A binary header that starts with "solid" (as many exporters write) and a cut file: the
  // binary message, not an ASCII parser's.
  write_binary_stl(dir / "solid-cut.stl", cube(), "solid exported by a CAD program");
  fs::resize_file(dir / "solid-cut.stl", fs::file_size(dir / "solid-cut.stl") - 10);
  EXPECT_EQ(error_of(dir / "solid-cut.stl"), (dir / "solid-cut.stl").string() +
                                                 ": binary STL header claims 12 triangles; the file has room for 11 "
                                                 "(it ends early)");
  std::ofstream(dir / "short.stl", std::ios::binary) << "tiny";
  EXPECT_NE(error_of(dir / "short.stl").find("short.stl: is not an STL: 4 bytes"), std::string::npos);
  std::vector<Facet> facets = cube();
  facets[4][1].y = std::numeric_limits<float>::quiet_NaN();
  write_binary_stl(dir / "nan.stl", facets);
  EXPECT_EQ(error_of(dir / "nan.stl"),
            (dir / "nan.stl").string() + ": non-finite coordinates (NaN or infinity) in facet 5");
  facets[4][1].y = std::numeric_limits<float>::infinity();
  write_binary_stl(dir / "inf.stl", facets);
  EXPECT_NE(error_of(dir / "inf.stl").find("in facet 5"), std::string::npos);
  // Through import_meshes too: the file first, then the problem.
  try {
    (void)import_meshes(dir / "cut.stl");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir / "cut.stl").string() + ": binary STL header claims", 0), 0u);
  }
}

}  // namespace
}  // namespace cs::io
