#pragma once
// VTK's XML readers allocate what a piece's NumberOfPoints and NumberOfCells say before
// reading its arrays (and abort past what they can): counts the file cannot hold, or that the
// memory budget cannot, are refused first.
#include <filesystem>

#include <cs/io/read_policy.h>

namespace cs::ugrid {

// Reads the XML of `file` (all of it up to its appended raw data, in chunks) and throws
// io::IoError for a piece whose counts need more than the file holds, or pieces that need
// more in all than that or than the policy's memory budget.
void check_vtk_xml_counts(const std::filesystem::path& file, const io::ReadPolicy& policy);

}  // namespace cs::ugrid
