#pragma once
// Vector fields from files: one grid (.vti, .vtk, .nrrd, .nhdr; see grid_data.h), or an
// unsteady field as a time series: a ParaView collection (.pvd) or a numbered pattern whose
// '#' run stands for the step number ("U_###.vti" matches U_000.vti, U_001.vti, ...).
#include <filesystem>
#include <memory>

#include <cs/flow/analytic_fields.h>

#include "cs/io/grid_data.h"

namespace cs::io {

// The grid's vector array (grid.vectors()) and fluid mask as a trilinear field. Throws
// IoError naming `file` when there are no vectors or a vector is not finite.
[[nodiscard]] flow::GridField grid_vector_field(const GridData& grid, const std::filesystem::path& file);

struct TimeSeriesOptions {
  double time_step = 1;  // numbered patterns: the time of step number n is n * time_step
};

// Any of the above by its name. Throws IoError naming the file and the problem.
//
// `policy` (read_policy.h; a parameter of its own, not in TimeSeriesOptions, so that
// aggregate initialisations of the options stay complete): every grid is read under it as
// read_grid says, and a series' steps share its memory budget (each step is read with what
// the steps before it left). A .pvd member and a numbered file must lie in the series'
// folder, a symbolic link leading out included, unless policy.allow_external_files:
// "u.pvd: member '../x.vti' is outside the model's folder /data (give --allow-external-files
// to read it)".
[[nodiscard]] std::shared_ptr<const flow::VectorField> read_vector_field(const std::filesystem::path& file,
                                                                         const TimeSeriesOptions& options = {},
                                                                         const ReadPolicy& policy = {});
[[nodiscard]] bool is_field_file(const std::filesystem::path& file);

}  // namespace cs::io
