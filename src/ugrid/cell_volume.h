#pragma once
// Which cells of an unstructured grid have zero volume (a point can never be found in them).
// Our own arithmetic for the linear cells a solver writes, instead of VTK's vtkCellSizeFilter:
// that one builds a cell object, its triangulation and a vtkTetra with its own points array
// per cell: 16 s for the motorbike's 495,694 cells, where the whole check (finite vectors,
// cell types, these volumes) now takes 0.1 s (docs/cli.md has the command).
#include <cstddef>

#include <vtkType.h>

class vtkUnstructuredGrid;

namespace cs::ugrid {

// The volume of cell c as the sum of the absolute volumes of tetrahedra that fill it (the
// volume itself for a convex cell with flat faces), so that it is zero exactly when every one
// of them is flat: a cell collapsed onto a plane, a line or a point. Tetrahedra, pyramids,
// wedges, hexahedra and voxels by their corners (VTK's point order); other 3D cells
// (polyhedra, quadratic cells) by VTK's own triangulation; cells that are not 3D (faces,
// lines, vertices) have none.
[[nodiscard]] double cell_volume(vtkUnstructuredGrid& grid, vtkIdType c);

// The cells whose cell_volume is not positive.
[[nodiscard]] std::size_t count_degenerate_cells(vtkUnstructuredGrid& grid);

}  // namespace cs::ugrid
