#pragma once
// The standard views of a model, the same for `--view` and the viewer's view buttons:
// front, top, side and iso, relative to the model's up axis.
#include <optional>
#include <string>

#include "cs/geom/camera.h"
#include "cs/geom/ray.h"

namespace cs::geom {

enum class StandardView { Front, Top, Side, Iso };

// "front", "top", "side", "iso"; nullopt for anything else.
[[nodiscard]] std::optional<StandardView> standard_view_from_string(const std::string& name);
// The names above, comma-separated, for messages and help.
[[nodiscard]] std::string standard_view_names();

// From the target towards the eye, unit length, for a model whose up axis is `up`: front
// from cross(x, up) (-y for z up, +z for y up), side from +x (made perpendicular to up),
// top from up, iso from front + side + up.
[[nodiscard]] Vec3 standard_view_direction(StandardView view, const Vec3& up);

// The view framed as model_camera frames a model (40 degrees, the bounding sphere nearly
// filling the view); `up` stays the camera's up, except looking down (top), where the
// model's back (-front) is up on the screen.
[[nodiscard]] Camera standard_view_camera(const Bounds& bounds, const Vec3& up, StandardView view);

}  // namespace cs::geom
