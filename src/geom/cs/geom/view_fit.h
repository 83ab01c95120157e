#pragma once
// The first view of a model framed by what is drawn, not by its bounding sphere: a crank
// arm's box centre is not the middle of its picture, and a sphere round a long part leaves
// it small, or cut at the bottom where the 40-degree view looks down on it.
#include "cs/geom/camera.h"
#include "cs/geom/scene.h"

namespace cs::geom {

// `c` moved (along its view and sideways; its direction, up and field of view kept) so
// that the scene's points (mesh vertices, curve and line points, the corners of analytic
// surfaces' and volumes' bounds) fill an image of this aspect (width / height): centred in
// it, the outermost at `fill` of the half-width or half-height, whichever is reached first.
// An orthographic camera gets the view height that does so. `c` as it is for an empty scene.
[[nodiscard]] Camera fitted_camera(const Camera& c, const Scene& scene, double aspect, double fill = 0.85);

}  // namespace cs::geom
