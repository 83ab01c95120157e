#pragma once
// Vertex normals for meshes that come without them.
#include "cs/geom/triangle_mesh.h"

namespace cs::geom {

// Angle-weighted vertex normals with a crease angle (radians): at each corner, the normals
// of the faces around its vertex that lie within `crease` of the corner's own face are
// summed, each weighted by its angle at the vertex (so the result does not depend on how
// polygons were triangulated). Corners whose normals differ get vertices of their own, so
// edges sharper than `crease` stay sharp. Degenerate faces contribute nothing.
void smooth_normals(TriangleMesh& mesh, double crease);

}  // namespace cs::geom
