// The legacy cell lists' check (src/ugrid/vtk_legacy_cells.cpp): lines VTK 9.2's reader
// frees a buffer twice on (ugrid_fuzz's finding) are refused first; good files pass.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <cs/io/io_error.h>
#include <cs/ugrid/unstructured_field.h>

#include "support/temp_dir.h"
#include "vtk_legacy_cells.h"

namespace cs::ugrid {
namespace {
namespace fs = std::filesystem;

std::string error_of(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  try {
    check_vtk_legacy_cells(file);
  } catch (const io::IoError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kGrid = "# vtk DataFile Version 3.0\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                          "0 0 0 1 0 0 0 1 0 0 0 1\n";

TEST(VtkLegacyCells, AListThatCannotHoldItsCellsIsRefused) {
  const fs::path dir = test::temp_dir();
  EXPECT_EQ(error_of(dir / "good.vtk", kGrid + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"), "no error");
  EXPECT_NE(error_of(dir / "few.vtk", kGrid + "CELLS 5 1\n4 0 1 2 3\nCELL_TYPES 1\n10\n")
                .find("CELLS says 5 cells in 1 numbers: each cell takes at least one"),
            std::string::npos);
  EXPECT_NE(error_of(dir / "negative.vtk", kGrid + "POLYGONS -1 4\n3 0 1 2\n").find("POLYGONS says -1 cells"),
            std::string::npos);
  // The counts read across lines, as VTK reads them (the fuzzer's first finding of the kind,
  // fuzz/findings/ugrid-bad-free-cc603c86.bin, has "CELLS 105" then "4 0 1 2 3").
  EXPECT_NE(error_of(dir / "split.vtk", kGrid + "CELLS 105\n4 0 1 2 3\n").find("CELLS says 105 cells in 4 numbers"),
            std::string::npos);
  EXPECT_EQ(error_of(dir / "split-good.vtk", kGrid + "CELLS 1\n5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"), "no error");
  // Version 5: offsets and connectivity, each its own array.
  const std::string v5 = "# vtk DataFile Version 5.1\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                         "0 0 0 1 0 0 0 1 0 0 0 1\n";
  EXPECT_EQ(error_of(dir / "good5.vtk", v5 + "CELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n"),
            "no error");
  EXPECT_NE(error_of(dir / "bad5.vtk", v5 + "CELLS 5 1\n4 0 1 2 3\n").find("CELLS is not followed by its OFFSETS"),
            std::string::npos);
  EXPECT_EQ(error_of(dir / "split5.vtk", v5 + "CELLS 2\n4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n"),
            "no error");
}

TEST(VtkLegacyCells, LongLinesAreCutNotHeldAndTheirCountsReadWhole) {
  const fs::path dir = test::temp_dir();
  // VTK tells a keyword by its start, in any case.
  EXPECT_NE(error_of(dir / "prefix.vtk", kGrid + "cellsX 5 1\n4 0 1 2 3\n").find("cellsX says 5 cells in 1 numbers"),
            std::string::npos);
  // A line is kept to its first 255 bytes; a count the cut splits ("1|5") is read whole.
  const std::string pad(255 - 1 - 6, ' ');  // "CELLS " and the pad end one byte into "15"
  EXPECT_NE(error_of(dir / "straddle.vtk", kGrid + "CELLS " + pad + "15 10\n4 0 1 2 3\n")
                .find("CELLS says 15 cells in 10 numbers"),
            std::string::npos);
  EXPECT_EQ(error_of(dir / "straddle-good.vtk", kGrid + "CELLS " + pad + "1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"),
            "no error");
}

TEST(VtkLegacyCells, WordsThatOnlyLookLikeACellListAreLeftToVtk) {
  const fs::path dir = test::temp_dir();
  const std::string v5 = "# vtk DataFile Version 5.1\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                         "0 0 0 1 0 0 0 1 0 0 0 1\n";
  const std::string cells5 = "CELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n";
  // FIELD arrays whose names start as a cell list's keyword: their type follows the counts.
  EXPECT_EQ(error_of(dir / "field5.vtk", v5 + cells5 + "CELL_TYPES 1\n10\nCELL_DATA 1\nFIELD FieldData 1\n"
                                                     "CellsArea 1 1 double\n0.5\n"),
            "no error");
  EXPECT_EQ(error_of(dir / "field3.vtk", kGrid + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\nCELL_DATA 1\n"
                                                 "FIELD FieldData 1\nLinesDir 3 1 float\n1 0 0\n"),
            "no error");
  // The title is any text.
  EXPECT_EQ(error_of(dir / "title.vtk", "# vtk DataFile Version 3.0\nCELLS 5 1\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                                        "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"),
            "no error");
  // A keyword without counts does not end the check.
  EXPECT_NE(error_of(dir / "after.vtk", kGrid + "LINES x\nCELLS 5 1\n4 0 1 2 3\n").find("CELLS says 5 cells"),
            std::string::npos);
  // Version 5's OFFSETS is the next word, as VTK reads it: after a blank line, or on the counts' line.
  EXPECT_EQ(error_of(dir / "blank5.vtk", v5 + "CELLS 2 4\n\nOFFSETS vtktypeint64\n0 4\n"), "no error");
  EXPECT_EQ(error_of(dir / "inline5.vtk", v5 + "CELLS 2 4 OFFSETS vtktypeint64\n0 4\n"), "no error");
  EXPECT_EQ(error_of(dir / "split-inline5.vtk", v5 + "CELLS 2\n4 OFFSETS vtktypeint64\n0 4\n"), "no error");
}

// A field of /proc/self/status in KiB ("VmHWM:", the peak resident set), 0 if it is missing.
long status_kib(const std::string& field) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(field, 0) == 0) return std::strtol(line.c_str() + field.size(), nullptr, 10);
  return 0;
}

// A binary array with no line end in 64 MiB was one line, read whole into a string by the
// check's first version: memory as large as the file, outside the reader child's budget.
TEST(VtkLegacyCells, ALineAsLongAsTheFileIsNotHeldInMemory) {
  const fs::path file = test::temp_dir() / "long-line.vtk";
  {
    std::ofstream out(file, std::ios::binary);
    out << kGrid;
    const std::string block(1 << 20, 'x');
    for (int i = 0; i < 64; ++i) out << block;
    out << "\nCELLS 5 1\n4 0 1 2 3\n";
  }
  // The peak from here on: Linux sets the high-water mark back to the present RSS, so that no
  // earlier test's peak in this process can hide this one's.
  std::ofstream reset("/proc/self/clear_refs");
  reset << "5" << std::flush;
  ASSERT_TRUE(reset) << "cannot reset this process's peak RSS (/proc/self/clear_refs)";
  const long before = status_kib("VmHWM:");
  ASSERT_GT(before, 0);
  try {
    check_vtk_legacy_cells(file);
    ADD_FAILURE() << "the cell list after the long line was not checked";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("CELLS says 5 cells in 1 numbers"), std::string::npos) << e.what();
  }
  EXPECT_LT(status_kib("VmHWM:") - before, 16 * 1024) << "KiB more at the peak";  // the line: 64 MiB
}

TEST(VtkLegacyCells, TheFuzzersDoubleFreeIsRefusedBeforeVtkReadsIt) {
  // Under the sanitizers VTK's reader child reported a double free on it (a finding, which
  // stops the program); in release builds VTK refused it in another error.
  const fs::path file = fs::path(CS_SOURCE_DIR) / "fuzz/findings/ugrid-cells-double-free-c4747fc1.vtk";
  try {
    (void)UnstructuredField::read(file, "U");
    ADD_FAILURE() << "read";
  } catch (const io::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("CELLS is not followed by its OFFSETS"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cs::ugrid
