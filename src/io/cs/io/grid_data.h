#pragma once
// Point data on a regular or rectilinear grid, as the grid readers give it: the vector fields
// of flow (issue 6) and the scalar volumes (issue 7) both come from here.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <cs/core/math.h>
#include <glm/vec3.hpp>

#include "cs/io/read_policy.h"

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
//
// `policy` (read_policy.h) is checked before anything is allocated for the data a header
// promises: more samples on an axis than 100000, more data than the file has room for
// ("header claims 100000x100000x1000 samples of 4 bytes (37.3 TiB); the data file has room
// for 10 bytes"), or more than the memory budget (what the reader holds at once: the file's
// bytes where it reads them whole, the decoded arrays, teem's copy) are refused. An NRRD
// "data file" (one name, a LIST or a %d pattern) must stay in the header's folder unless
// policy.allow_external_files.
[[nodiscard]] GridData read_grid(const std::filesystem::path& file, const ReadPolicy& policy = {});
[[nodiscard]] bool is_grid_file(const std::filesystem::path& file);

// Each reader on its own (read_grid dispatches to them); `policy` as for read_grid.
[[nodiscard]] GridData read_vti(const std::filesystem::path& file, const ReadPolicy& policy = {});
[[nodiscard]] GridData read_vtk_legacy_grid(const std::filesystem::path& file, const ReadPolicy& policy = {});
// read_nrrd runs teem in this process; read_grid runs it in a child (io::read_isolated).
[[nodiscard]] GridData read_nrrd(const std::filesystem::path& file, const ReadPolicy& policy = {});
// The bytes reading an NRRD reads: its header's file and the data files it names (the time
// its reader is given). Throws IoError for a data file outside the folder, as read_nrrd.
[[nodiscard]] double nrrd_bytes_to_read(const std::filesystem::path& file, const ReadPolicy& policy = {});

// The DATASET of a legacy VTK file ("STRUCTURED_POINTS", "UNSTRUCTURED_GRID", "POLYDATA",
// ...) from its header, or empty when it is not one: which reader a .vtk goes to.
[[nodiscard]] std::string legacy_vtk_dataset(const std::filesystem::path& file);

// Checks what every reader promises: dims >= 1, arrays of the right size, positive spacing
// ("spacing 0 on axis 2: must be positive", axes counted from 0) and a finite origin, or
// increasing axes. Throws IoError naming `file`.
void check_grid(const GridData& grid, const std::filesystem::path& file);

// IoError for a missing file, a directory or an empty file (the common messages, for
// readers that hand the path to a library); reads nothing.
void check_readable_file(const std::filesystem::path& file);
// The whole file's bytes; IoError for a missing, unreadable or empty file, and for a file
// larger than policy.memory_budget ("the whole file needs 10.0 MiB, over the memory budget
// of 1.0 MiB (--memory-budget)"), before it is read.
[[nodiscard]] std::string read_file_bytes(const std::filesystem::path& file, const ReadPolicy& policy = {});

}  // namespace cs::io
