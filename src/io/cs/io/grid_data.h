#pragma once
// Point data on a regular or rectilinear grid, as the grid readers give it: the vector fields
// of flow (issue 6) and the scalar volumes (issue 7) both come from here.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <cs/core/math.h>
#include <glm/vec3.hpp>

namespace cs::io {

struct GridArray {
  std::string name;
  int components = 1;
  std::vector<float> values;  // components per point, points x fastest
};

struct GridData {
  glm::ivec3 dims{0};
  core::Vec3 origin{0}, spacing{1};
  // Rectilinear grids: the coordinates of each axis (then origin and spacing are unused).
  std::array<std::vector<double>, 3> axes;
  std::vector<GridArray> arrays;
  std::string active_vectors, active_scalars;  // names the file marks as active, if any

  [[nodiscard]] std::size_t points() const {
    return static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * static_cast<std::size_t>(dims.z);
  }
  [[nodiscard]] const GridArray* find(const std::string& name) const;
  // The array a vector field is made of: the active vectors, else the first with 3 components.
  [[nodiscard]] const GridArray* vectors() const;
  // The fluid mask: an array named "mask" or "vtkValidPointMask" (nonzero: fluid), or null.
  [[nodiscard]] const GridArray* mask() const;
};

// Reads a grid by its extension: .vti (VTK XML ImageData), .vtk (legacy STRUCTURED_POINTS or
// RECTILINEAR_GRID), .nrrd / .nhdr (NRRD, through teem). Throws IoError naming the file and
// the problem.
[[nodiscard]] GridData read_grid(const std::filesystem::path& file);
[[nodiscard]] bool is_grid_file(const std::filesystem::path& file);

// Each reader on its own (read_grid dispatches to them).
[[nodiscard]] GridData read_vti(const std::filesystem::path& file);
[[nodiscard]] GridData read_vtk_legacy_grid(const std::filesystem::path& file);
[[nodiscard]] GridData read_nrrd(const std::filesystem::path& file);

// The DATASET of a legacy VTK file ("STRUCTURED_POINTS", "UNSTRUCTURED_GRID", "POLYDATA",
// ...) from its header, or empty when it is not one: which reader a .vtk goes to.
[[nodiscard]] std::string legacy_vtk_dataset(const std::filesystem::path& file);

// Checks what every reader promises: dims >= 1, arrays of the right size, positive spacing
// or increasing axes. Throws IoError naming `file`.
void check_grid(const GridData& grid, const std::filesystem::path& file);

// IoError for a missing file, a directory or an empty file (the common messages, for
// readers that hand the path to a library); reads nothing.
void check_readable_file(const std::filesystem::path& file);
// The whole file's bytes; IoError for a missing, unreadable or empty file.
[[nodiscard]] std::string read_file_bytes(const std::filesystem::path& file);

}  // namespace cs::io
