#pragma once
// Curvature of a triangle mesh, estimated per vertex by fitting a polynomial height
// function (a jet, CGAL's Monge_via_jet_fitting) to the vertex's topological neighbours,
// so that renderers can interpolate it per pixel (the tensors, core/curvature.h).
#include <functional>
#include <vector>

#include <cs/core/curvature.h>

#include "cs/geom/exact_normals.h"
#include "cs/geom/triangle_mesh.h"

namespace cs::geom {

// Points a fit takes at least: the 2-ring, grown to the 3-ring where it has fewer.
inline constexpr int kJetFitDegree = 3;
inline constexpr int kMinimumFitPoints = 16;

// One tensor per vertex, signed against the vertex normals (the faces' area-weighted
// normals where the mesh has none); NaN entries where no fit is possible (an isolated
// vertex, a corner of too few neighbours, collinear neighbours). Runs on all cores;
// `progress` (may be empty) gets the fraction done, and may throw to stop the estimate.
[[nodiscard]] std::vector<core::CurvatureTensor> estimate_vertex_curvature(
    const TriangleMesh& mesh, const std::function<void(double)>& progress = {});

// One tensor per vertex from the exact surfaces behind mesh `mesh_index` (a CAD part's
// B-rep, exact_normals.h) at the vertex itself: exact at the vertices, for renderers that
// interpolate between them (the gl backend). Where the surface has none at a vertex (a
// pole, an apex) its value 1% of the way into a triangle stands in; NaN entries where no
// triangle of the vertex has a surface behind it.
[[nodiscard]] std::vector<core::CurvatureTensor> exact_vertex_curvature(const TriangleMesh& mesh, unsigned mesh_index,
                                                                        const ExactNormals& exact);

}  // namespace cs::geom
