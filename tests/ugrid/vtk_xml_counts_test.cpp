// The VTK XML counts check (src/ugrid/vtk_xml_counts.cpp) reads the whole XML in chunks:
// a count cut by a chunk's end, hidden behind a comment, or made of padding is still read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <cs/io/io_error.h>

#include "support/temp_dir.h"
#include "vtk_xml_counts.h"

namespace cs::ugrid {
namespace {
namespace fs = std::filesystem;

constexpr std::size_t kChunk = std::size_t{1} << 20;  // the check's chunk

std::string head(const std::string& vtkfile_attributes = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"" + vtkfile_attributes +
         ">\n<UnstructuredGrid>\n";
}

std::string error_of(const fs::path& file, const std::string& text, const io::ReadPolicy& policy = {}) {
  std::ofstream(file, std::ios::binary) << text;
  try {
    check_vtk_xml_counts(file, policy);
  } catch (const io::IoError& e) {
    return e.what();
  }
  return "no error";
}

TEST(VtkXmlCounts, ACountAcrossAChunksEndIsReadWhole) {
  const fs::path dir = test::temp_dir();
  // The attribute starts 100 bytes before the first chunk ends, its value padded with 100
  // spaces: its digits lie in the next chunk.
  const std::string attribute = "<Piece NumberOfPoints=\"";
  const std::size_t start = kChunk - 100;
  std::string text = head() + "<!-- ";
  text += std::string(start - text.size() - 4, 'x') + " -->";
  ASSERT_EQ(text.size(), start);
  text += attribute + std::string(100, ' ') + "999999999999\" NumberOfCells=\"1\">\n";
  text += "</Piece></UnstructuredGrid></VTKFile>\n";
  EXPECT_NE(error_of(dir / "cut.vtu", text).find("header claims 999999999999 points"), std::string::npos)
      << error_of(dir / "cut.vtu", text).substr(0, 200);
  // The same count within the first chunk, for comparison.
  EXPECT_NE(error_of(dir / "small.vtu", head() + attribute + "999999999999\" NumberOfCells=\"1\"></Piece></UnstructuredGrid></VTKFile>\n")
                .find("header claims 999999999999 points"),
            std::string::npos);
}

TEST(VtkXmlCounts, NeitherACommentNorAnAttributeElsewhereChangesTheCheck) {
  const fs::path dir = test::temp_dir();
  const std::string piece = "<Piece NumberOfPoints=\"100000000\" NumberOfCells=\"1\"></Piece></UnstructuredGrid></VTKFile>\n";
  // "<AppendedData" in a comment does not end the XML; "compressor=" outside the VTKFile tag
  // does not let counts a thousand times the file's size through.
  EXPECT_NE(error_of(dir / "c.vtu", head() + "<!-- <AppendedData --><!-- compressor=\"vtkZLibDataCompressor\" -->" + piece)
                .find("header claims 100000000 points"),
            std::string::npos);
  // A compressed file's arrays may inflate: the same count is let through there (room x 1032).
  const std::string compressed = head(" compressor=\"vtkZLibDataCompressor\"") + std::string(2000000, ' ') + piece;
  EXPECT_EQ(error_of(dir / "z.vtu", compressed), "no error");
  // A value that never ends is refused, not read into memory to the file's end.
  EXPECT_NE(error_of(dir / "v.vtu", head() + "<Piece NumberOfPoints=\"" + std::string(3 * kChunk, '1')).find("over 4096 characters"),
            std::string::npos);
}

TEST(VtkXmlCounts, PiecesAreSummedAndHeldToTheBudget) {
  const fs::path dir = test::temp_dir();
  std::string text = head();
  for (int i = 0; i < 4; ++i) text += "<Piece NumberOfPoints=\"100\" NumberOfCells=\"10\"></Piece>";
  text += std::string(20000, ' ') + "</UnstructuredGrid></VTKFile>\n";
  // 4 pieces of 100 points (12 bytes each at least) and 10 cells (2 bytes): 4880 bytes.
  io::ReadPolicy small;
  small.memory_budget = 4000;
  EXPECT_NE(error_of(dir / "p.vtu", text, small).find("its pieces' 400 points and 40 cells needs 4.8 KiB, over the memory budget"),
            std::string::npos)
      << error_of(dir / "p.vtu", text, small);
  small.memory_budget = 5000;
  EXPECT_EQ(error_of(dir / "p.vtu", text, small), "no error");
}

}  // namespace
}  // namespace cs::ugrid
