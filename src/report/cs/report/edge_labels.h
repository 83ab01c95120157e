#pragma once
// Numbers over a rendered image at points of its scene (render --edge-labels: each CAD edge's
// number at its midpoint, so that a row of `cycleshade continuity` can be found on the part).
// Drawn through canvas.h; it knows nothing of CAD: points, texts, colours and the camera.
#include <functional>
#include <vector>

#include <cs/geom/camera.h>
#include <cs/geom/scene.h>

namespace cs::report {

// The depth of the surface seen in pixel (x, y), along the view as geom::project_to_image
// measures it (world units), 0 where the pixel shows no surface: what hides a label.
using SurfaceDepth = std::function<double(int x, int y)>;

// Draws each label's text into `rgb` (width * height * 3, linear, row 0 at the top),
// centred on where `camera` projects its point: in the 13 px font, in the label's colour on a
// dark box, the farthest first so that nearer ones lie on top. A box at the border is moved
// inside. Left out: labels whose point projects outside the image or behind the eye, and,
// where `depth` is given, those more than `depth_tolerance` (world units) behind the surface
// in their pixel. `alpha` (null, empty, or width * height: an image over a transparent
// background) is set to 1 under the boxes. Returns how many labels were drawn.
int draw_edge_labels(int width, int height, std::vector<float>& rgb, const geom::Camera& camera,
                     const std::vector<geom::Label>& labels, std::vector<float>* alpha = nullptr,
                     const SurfaceDepth& depth = {}, double depth_tolerance = 0);

}  // namespace cs::report
