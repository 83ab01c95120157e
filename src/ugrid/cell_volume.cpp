#include "cell_volume.h"

#include <array>
#include <cmath>

#include <vtkCellType.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>

namespace cs::ugrid {
namespace {

using Tet = std::array<int, 4>;  // corners of a cell, by their place in its point list

// Tetrahedra that fill each linear cell, in VTK's point order (vtkCellType.h's pictures).
constexpr std::array<Tet, 1> kTetra{{{0, 1, 2, 3}}};
constexpr std::array<Tet, 2> kPyramid{{{0, 1, 2, 4}, {0, 2, 3, 4}}};  // base 0-3, apex 4
constexpr std::array<Tet, 3> kWedge{{{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}}};  // triangles 0-2 and 3-5
// Base 0-3, top 4-7: the four corners cut off at 0, 2, 5 and 7, and the tetrahedron between.
constexpr std::array<Tet, 5> kHexahedron{{{0, 1, 3, 4}, {1, 2, 3, 6}, {1, 4, 5, 6}, {3, 4, 6, 7}, {1, 3, 4, 6}}};
// A voxel's points go x fastest: the hexahedron's with 2 and 3, and 6 and 7, swapped.
constexpr std::array<Tet, 5> kVoxel{{{0, 1, 2, 4}, {1, 3, 2, 7}, {1, 4, 5, 7}, {2, 4, 7, 6}, {1, 2, 4, 7}}};

double tet_volume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                  u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

// The cell's corners are fetched once (up to 8), then its tetrahedra summed.
template <std::size_t N>
double volume_of(vtkUnstructuredGrid& grid, const vtkIdType* ids, vtkIdType n, const std::array<Tet, N>& tets) {
  double p[8][3];
  for (vtkIdType k = 0; k < n; ++k) grid.GetPoint(ids[k], p[k]);
  double sum = 0;
  for (const Tet& t : tets) sum += tet_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  return sum;
}

// Any other 3D cell: VTK's triangulation of it, which comes as tetrahedra.
double triangulated_volume(vtkUnstructuredGrid& grid, vtkIdType c) {
  vtkNew<vtkGenericCell> cell;
  grid.GetCell(c, cell);
  if (cell->GetCellDimension() != 3) return 0;
  vtkNew<vtkIdList> ids;
  vtkNew<vtkPoints> points;
  if (!cell->Triangulate(0, ids, points)) return 0;
  double sum = 0;
  for (vtkIdType i = 0; i + 3 < points->GetNumberOfPoints(); i += 4) {
    double p[4][3];
    for (int k = 0; k < 4; ++k) points->GetPoint(i + k, p[k]);
    sum += tet_volume(p[0], p[1], p[2], p[3]);
  }
  return sum;
}

}  // namespace

double cell_volume(vtkUnstructuredGrid& grid, vtkIdType c) {
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  grid.GetCellPoints(c, n, ids);
  switch (grid.GetCellType(c)) {
    case VTK_TETRA: if (n == 4) return volume_of(grid, ids, n, kTetra); break;
    case VTK_PYRAMID: if (n == 5) return volume_of(grid, ids, n, kPyramid); break;
    case VTK_WEDGE: if (n == 6) return volume_of(grid, ids, n, kWedge); break;
    case VTK_HEXAHEDRON: if (n == 8) return volume_of(grid, ids, n, kHexahedron); break;
    case VTK_VOXEL: if (n == 8) return volume_of(grid, ids, n, kVoxel); break;
    default: break;
  }
  return triangulated_volume(grid, c);
}

std::size_t count_degenerate_cells(vtkUnstructuredGrid& grid) {
  std::size_t n = 0;
  for (vtkIdType c = 0; c < grid.GetNumberOfCells(); ++c)
    if (!(cell_volume(grid, c) > 0)) ++n;
  return n;
}

}  // namespace cs::ugrid
