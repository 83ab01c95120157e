#pragma once
// Unstructured CFD grids (VTK XML .vtu and legacy UNSTRUCTURED_GRID .vtk, as OpenFOAM's
// foamToVTK writes them) read and located with VTK (optional module CS_WITH_VTK).
//
// The field is evaluated on the solver's own cells: a static cell locator finds the cell
// around a point and the cell's interpolation functions weigh its point vectors, so lines
// see the mesh as the solver did (its resolution changes included) and no resampling error
// is added. resample() makes a regular GridField of a chosen resolution for speed.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include <cs/flow/analytic_fields.h>
#include <cs/io/read_policy.h>

namespace cs::ugrid {

struct GridSummary {
  std::size_t points = 0, cells = 0;
  std::map<std::string, std::size_t> cells_by_type;  // "hexahedron" -> count
  std::size_t degenerate = 0;  // cells of zero volume (never found by the locator)
  std::string vectors;         // the array the field is made of
};

// What a read reports while it works. Either may be empty, and either may throw to cancel the
// read (the exception comes out of read()).
struct ReadReport {
  // The step it begins, one line: "reading near_cells.vtu ...", "checking 495694 cells ...",
  // "building the cell locator ...".
  std::function<void(const std::string&)> status;
  // The fraction of the file VTK's reader has read, 0..1.
  std::function<void(double)> progress;
};

class UnstructuredField final : public flow::VectorField {
 public:
  // Reads `file`; `array`: the point-data vector array, or empty for the active vectors or
  // else the first 3-component array. VTK parses it in a child process under `policy`'s
  // memory budget (io::read_isolated). Throws io::IoError naming the file and the problem.
  static std::shared_ptr<const UnstructuredField> read(const std::filesystem::path& file, const std::string& array = "",
                                                       const ReadReport& report = {}, const io::ReadPolicy& policy = {});
  ~UnstructuredField() override;

  [[nodiscard]] std::optional<flow::Vec3> at(const flow::Vec3& p, double t) const override;
  [[nodiscard]] geom::Bounds domain() const override;
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] const GridSummary& summary() const { return summary_; }

  // Samples the field on a dims grid over its domain (VTK's vtkResampleToImage); points in
  // no cell are masked.
  [[nodiscard]] flow::GridField resample(const glm::ivec3& dims) const;

  struct Impl;

 private:
  UnstructuredField() = default;
  std::unique_ptr<Impl> impl_;
  GridSummary summary_;
  std::string name_;
};

// .vtu, or a legacy .vtk whose DATASET is UNSTRUCTURED_GRID.
[[nodiscard]] bool is_unstructured_file(const std::filesystem::path& file);

}  // namespace cs::ugrid
