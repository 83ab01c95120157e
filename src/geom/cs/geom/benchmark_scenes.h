#pragma once
// The scenes of `cycleshade bench` (issue 3), made in code.
#include <cstddef>

#include "cs/geom/scene.h"

namespace cs::geom {

// The paper's viewport-filling quadrilateral: two triangles that fill an orthographic view
// exactly, with vertex normals tilted 40 degrees apart so that the shading varies over it.
[[nodiscard]] Scene quad_scene(double aspect);

// A smooth closed body (an ellipsoid 4.4 x 1.8 x 1.4, the proportions of a car) tessellated
// into exactly `triangles` triangles with unshared vertices (3 per triangle), as exported
// CAD meshes often are. The paper's car: 1,143,796 triangles, 3,431,388 vertices.
[[nodiscard]] Scene body_scene(std::size_t triangles, bool shared_vertices);

inline constexpr std::size_t kPaperCarTriangles = 1143796;

// The volume scenarios (the paper's Fig. 9c is a 256^3 CT scan): the Marschner-Lobb signal
// on n^3 samples, as its isosurface at 0.5 (`dvr` false) or by DVR through the "hot"
// transfer function over its range.
[[nodiscard]] Scene volume_bench_scene(int n, bool dvr);

}  // namespace cs::geom
