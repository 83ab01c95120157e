#pragma once
// Surfaces with vectors on their points (VTK PolyData, .vtp or legacy .vtk POLYDATA, such
// as a CFD case's wall with its wall shear stress), read through VTK for flow on surfaces
// with per-vertex vectors. Polygons are split into triangles; the vectors are projected
// onto the surface when traced (flow::SurfaceField).
#include <filesystem>
#include <string>
#include <vector>

#include <cs/geom/triangle_mesh.h>
#include <cs/io/read_policy.h>

namespace cs::ugrid {

struct SurfaceWithVectors {
  geom::TriangleMesh mesh;     // welded, with smooth normals
  std::vector<core::Vec3> vectors;  // one per vertex of `mesh`; empty if the file has none
  std::string array;           // the array they came from
};

// `array`: a point-data array of 3 components (empty: the active vectors, else the first
// such, else none). Throws io::IoError naming the file and the problem (a named array that
// is missing among them). VTK parses it in a child process under `policy`'s memory budget.
[[nodiscard]] SurfaceWithVectors read_surface_with_vectors(const std::filesystem::path& file, const std::string& array,
                                                           const io::ReadPolicy& policy = {});
// .vtp, or a legacy .vtk whose DATASET is POLYDATA.
[[nodiscard]] bool is_polydata_file(const std::filesystem::path& file);

}  // namespace cs::ugrid
