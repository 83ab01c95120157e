#include "cs/geom/standard_view.h"

#include <glm/geometric.hpp>

#include <cs/core/math.h>

#include "cs/geom/scene.h"

namespace cs::geom {

namespace {

struct Axes {
  Vec3 up, front, side;
};

Axes axes_of(const Vec3& up_in) {
  const Vec3 up = glm::length(up_in) > 0 ? glm::normalize(up_in) : Vec3{0, 0, 1};
  Vec3 side = Vec3{1, 0, 0} - up.x * up;
  if (glm::length(side) < 1e-6) side = Vec3{0, 1, 0} - up.y * up;  // up along x
  side = glm::normalize(side);
  return {up, glm::normalize(glm::cross(side, up)), side};
}

}  // namespace

std::optional<StandardView> standard_view_from_string(const std::string& name) {
  if (name == "front") return StandardView::Front;
  if (name == "top") return StandardView::Top;
  if (name == "side") return StandardView::Side;
  if (name == "iso") return StandardView::Iso;
  return std::nullopt;
}

std::string standard_view_names() { return "front, top, side, iso"; }

Vec3 standard_view_direction(StandardView view, const Vec3& up) {
  const Axes a = axes_of(up);
  switch (view) {
    case StandardView::Front: return a.front;
    case StandardView::Top: return a.up;
    case StandardView::Side: return a.side;
    case StandardView::Iso: break;
  }
  return glm::normalize(a.front + a.side + a.up);
}

Camera standard_view_camera(const Bounds& bounds, const Vec3& up, StandardView view) {
  Camera c = framing_camera(bounds, standard_view_direction(view, up), core::radians(40));
  const Axes a = axes_of(up);
  c.up = view == StandardView::Top ? -a.front : a.up;
  return c;
}

}  // namespace cs::geom
