#include "cs/ugrid/unstructured_field.h"

#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

#include <cs/io/file_extension.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>

#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkGenericCell.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkResampleToImage.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "cell_volume.h"
#include "vtk_errors.h"

namespace cs::ugrid {
namespace fs = std::filesystem;

struct UnstructuredField::Impl {
  // Which field a thread's cached cell belongs to: a number never reused, unlike an
  // address (a new field may be allocated where a freed one was).
  std::uint64_t id = 0;
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkNew<vtkStaticCellLocator> locator;
  vtkDataArray* vectors = nullptr;
  int max_cell_points = 0;
};

UnstructuredField::~UnstructuredField() = default;

namespace {

vtkSmartPointer<vtkUnstructuredGrid> read_grid(const fs::path& file, const std::function<void(double)>& progress,
                                               const io::ReadPolicy& policy) {
  const bool xml = io::lower_extension(file) == ".vtu";
  auto grid =
      read_with_vtk<vtkXMLUnstructuredGridReader, vtkUnstructuredGridReader, vtkUnstructuredGrid>(file, xml, policy, progress);
  if (!xml && !is_unstructured_file(file)) throw io::IoError(file, "is not a VTK unstructured grid");
  if (!grid || grid->GetNumberOfCells() == 0) throw io::IoError(file, "holds no cells");
  return grid;
}

void say(const ReadReport& report, const std::string& line) {
  if (report.status) report.status(line);
}

}  // namespace

std::shared_ptr<const UnstructuredField> UnstructuredField::read(const fs::path& file, const std::string& array,
                                                                const ReadReport& report, const io::ReadPolicy& policy) {
  std::shared_ptr<UnstructuredField> f(new UnstructuredField());
  f->impl_ = std::make_unique<Impl>();
  Impl& m = *f->impl_;
  static std::atomic<std::uint64_t> next_id{1};
  m.id = next_id++;
  say(report, "reading " + file.filename().string() + " ...");
  m.grid = read_grid(file, report.progress, policy);
  vtkPointData* pd = m.grid->GetPointData();
  m.vectors = array.empty() ? pd->GetVectors() : pd->GetArray(array.c_str());
  if (!m.vectors && array.empty())
    for (int i = 0; i < pd->GetNumberOfArrays() && !m.vectors; ++i)
      if (pd->GetArray(i) && pd->GetArray(i)->GetNumberOfComponents() == 3) m.vectors = pd->GetArray(i);
  if (!m.vectors)
    throw io::IoError(file, array.empty() ? "has no vector array (3 components) in its point data"
                                          : "has no point array '" + array + "'");
  if (m.vectors->GetNumberOfComponents() != 3) throw io::IoError(file, "array '" + array + "' is not a vector (3 components)");
  GridSummary& s = f->summary_;
  s.points = static_cast<std::size_t>(m.grid->GetNumberOfPoints());
  s.cells = static_cast<std::size_t>(m.grid->GetNumberOfCells());
  s.vectors = m.vectors->GetName() ? m.vectors->GetName() : "";
  for (vtkIdType i = 0; i < m.vectors->GetNumberOfTuples(); ++i) {
    double v[3];
    m.vectors->GetTuple(i, v);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      throw io::IoError(file, "vector '" + s.vectors + "' is not finite at point " + std::to_string(i));
  }
  if (m.vectors->GetNumberOfTuples() != m.grid->GetNumberOfPoints())
    throw io::IoError(file, "vector '" + s.vectors + "' has " + std::to_string(m.vectors->GetNumberOfTuples()) +
                                " values for " + std::to_string(s.points) + " points");
  say(report, "checking " + std::to_string(s.cells) + " cells ...");
  std::array<std::size_t, 256> by_type{};  // counted by type id (VTK stores them as bytes), named once
  vtkCellArray* cells = m.grid->GetCells();
  const vtkIdType points = m.grid->GetNumberOfPoints();
  vtkNew<vtkIdList> corners;
  for (vtkIdType c = 0; c < m.grid->GetNumberOfCells(); ++c) {
    ++by_type[static_cast<unsigned char>(m.grid->GetCellType(c))];
    m.max_cell_points = std::max(m.max_cell_points, static_cast<int>(cells->GetCellSize(c)));
    // A corner past the end would be read out of bounds by every later step (VTK checks none).
    cells->GetCellAtId(c, corners);
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
      if (const vtkIdType id = corners->GetId(k); id < 0 || id >= points)
        throw io::IoError(file, "cell " + std::to_string(c) + " names point " + std::to_string(id) + ", the file has " +
                                    std::to_string(points));
  }
  for (std::size_t t = 0; t < by_type.size(); ++t)
    if (by_type[t] > 0) s.cells_by_type[vtkCellTypes::GetClassNameFromTypeId(static_cast<int>(t))] = by_type[t];
  // Zero-volume cells cannot hold a point: counted so the user hears of them.
  s.degenerate = count_degenerate_cells(*m.grid);
  if (s.degenerate == s.cells) throw io::IoError(file, "every cell is degenerate (zero volume)");
  say(report, "building the cell locator ...");
  m.locator->SetDataSet(m.grid);
  m.locator->BuildLocator();
  f->name_ = file.stem().string();
  return f;
}

geom::Bounds UnstructuredField::domain() const {
  double b[6];
  impl_->grid->GetBounds(b);
  return {{b[0], b[2], b[4]}, {b[1], b[3], b[5]}};
}

std::optional<flow::Vec3> UnstructuredField::at(const flow::Vec3& p, double) const {
  // Each thread keeps its own cell and weights (the locator is shared and read-only), and
  // tries the cell it found last first: consecutive points of a line are mostly in one.
  struct Scratch {
    std::uint64_t owner = 0;
    vtkIdType last = -1;
    vtkSmartPointer<vtkGenericCell> cell = vtkSmartPointer<vtkGenericCell>::New();
    std::vector<double> weights;
  };
  thread_local Scratch s;
  if (s.owner != impl_->id) {
    s.owner = impl_->id;
    s.last = -1;
    s.weights.assign(static_cast<std::size_t>(impl_->max_cell_points) + 1, 0.0);
  }
  double x[3] = {p.x, p.y, p.z}, pcoords[3], closest[3], dist2;
  int sub = 0;
  bool inside = false;
  if (s.last >= 0) {
    impl_->grid->GetCell(s.last, s.cell);
    inside = s.cell->EvaluatePosition(x, closest, sub, pcoords, dist2, s.weights.data()) == 1;
  }
  if (!inside) {
    s.last = impl_->locator->FindCell(x, 0, s.cell, pcoords, s.weights.data());
    if (s.last < 0) return std::nullopt;
  }
  flow::Vec3 v{0};
  vtkIdList* ids = s.cell->GetPointIds();
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i) {
    double u[3];
    impl_->vectors->GetTuple(ids->GetId(i), u);
    v += s.weights[static_cast<std::size_t>(i)] * flow::Vec3{u[0], u[1], u[2]};
  }
  return v;
}

flow::GridField UnstructuredField::resample(const glm::ivec3& dims) const {
  vtkNew<vtkResampleToImage> r;
  r->SetInputDataObject(impl_->grid);
  r->SetSamplingDimensions(dims.x, dims.y, dims.z);
  r->UseInputBoundsOn();
  r->Update();
  vtkImageData* image = r->GetOutput();
  vtkDataArray* u = image->GetPointData()->GetArray(impl_->vectors->GetName());
  vtkDataArray* valid = image->GetPointData()->GetArray(r->GetMaskArrayName());
  const std::size_t n = static_cast<std::size_t>(dims.x) * dims.y * dims.z;
  std::vector<flow::Vec3> values(n);
  std::vector<unsigned char> mask(n, 1);
  for (std::size_t i = 0; i < n; ++i) {
    double t[3];
    u->GetTuple(static_cast<vtkIdType>(i), t);
    values[i] = {t[0], t[1], t[2]};
    if (valid) mask[i] = valid->GetTuple1(static_cast<vtkIdType>(i)) != 0 ? 1 : 0;
  }
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  return flow::GridField({origin[0], origin[1], origin[2]}, {spacing[0], spacing[1], spacing[2]}, dims, std::move(values),
                         std::move(mask), name_ + "-resampled");
}

bool is_unstructured_file(const fs::path& file) {
  const std::string e = io::lower_extension(file);
  if (e == ".vtu") return true;
  return e == ".vtk" && io::legacy_vtk_dataset(file) == "UNSTRUCTURED_GRID";
}

}  // namespace cs::ugrid
