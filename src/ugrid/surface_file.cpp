#include "cs/ugrid/surface_file.h"

#include <cmath>

#include <cs/io/file_extension.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include "vtk_errors.h"

namespace cs::ugrid {
namespace fs = std::filesystem;

bool is_polydata_file(const fs::path& file) {
  const std::string e = io::lower_extension(file);
  if (e == ".vtp") return true;
  return e == ".vtk" && io::legacy_vtk_dataset(file) == "POLYDATA";
}

SurfaceWithVectors read_surface_with_vectors(const fs::path& file, const std::string& array, const io::ReadPolicy& policy) {
  const auto poly =
      read_with_vtk<vtkXMLPolyDataReader, vtkPolyDataReader, vtkPolyData>(file, io::lower_extension(file) == ".vtp", policy);
  if (!poly || poly->GetNumberOfPolys() == 0) throw io::IoError(file, "holds no polygons");
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(poly);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  vtkPolyData* t = triangles->GetOutput();
  vtkPointData* pd = t->GetPointData();
  vtkDataArray* v = array.empty() ? pd->GetVectors() : pd->GetArray(array.c_str());
  if (!v && array.empty())
    for (int i = 0; i < pd->GetNumberOfArrays() && !v; ++i)
      if (pd->GetArray(i) && pd->GetArray(i)->GetNumberOfComponents() == 3) v = pd->GetArray(i);
  if (!v && !array.empty()) throw io::IoError(file, "has no point array '" + array + "'");
  if (v && v->GetNumberOfComponents() != 3) throw io::IoError(file, "point array '" + array + "' is not a vector (3 components)");
  SurfaceWithVectors out;
  out.array = v && v->GetName() ? v->GetName() : "";
  for (vtkIdType i = 0; i < t->GetNumberOfPoints(); ++i) {
    double p[3], u[3] = {0, 0, 0};
    t->GetPoint(i, p);
    if (v) v->GetTuple(i, u);
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p[c]) || !std::isfinite(u[c]))
        throw io::IoError(file, "point " + std::to_string(i) + " or its vector is not finite");
    out.mesh.positions.emplace_back(p[0], p[1], p[2]);
    if (v) out.vectors.push_back({u[0], u[1], u[2]});
  }
  vtkCellArray* polys = t->GetPolys();
  polys->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (polys->GetNextCell(n, ids))
    if (n == 3)
      for (int k = 0; k < 3; ++k) out.mesh.indices.push_back(static_cast<std::uint32_t>(ids[k]));
  if (out.mesh.indices.empty()) throw io::IoError(file, "holds no triangles");
  geom::compute_vertex_normals(out.mesh);
  return out;
}

}  // namespace cs::ugrid
