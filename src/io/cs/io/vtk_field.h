#pragma once
// Vector fields from VTK legacy files: DATASET STRUCTURED_POINTS, ASCII or BINARY
// (big-endian, as VTK writes), with VECTORS (float or double) as the field and an optional
// SCALARS array named "mask" (nonzero: fluid) whose zero points end field lines.
#include <filesystem>

#include <cs/flow/analytic_fields.h>

namespace cs::io {

// Throws IoError naming the file and the problem (not VTK, another dataset type, no
// vectors, data shorter than the dimensions promise, non-finite values, absurd sizes).
[[nodiscard]] flow::GridField read_vtk_structured_points(const std::filesystem::path& file);

}  // namespace cs::io
