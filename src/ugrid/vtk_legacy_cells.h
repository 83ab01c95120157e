#pragma once
// VTK 9.2's legacy reader frees a buffer twice when a cell list's line claims fewer numbers
// than its cells take (ugrid_fuzz found it: fuzz/findings/ugrid-cells-double-free-c4747fc1.vtk):
// such lines are refused before VTK reads the file.
#include <filesystem>

namespace cs::ugrid {

// Throws io::IoError for a CELLS, POLYGONS, LINES, VERTICES or TRIANGLE_STRIPS line of the
// legacy VTK `file` whose numbers cannot hold its cells (fewer than one a cell, or negative),
// or, in a version 5 file, that is not followed by its OFFSETS.
void check_vtk_legacy_cells(const std::filesystem::path& file);

}  // namespace cs::ugrid
