#include "cs/report/edge_labels.h"

#include <algorithm>
#include <cmath>

#include "cs/report/canvas.h"

namespace cs::report {
namespace {

constexpr int kPad = 2;           // pixels of box around the text
constexpr float kBoxAlpha = 0.8f;  // the box dims what lies under it, so any colour reads on it
constexpr Ink kBox{0.02f, 0.02f, 0.03f};

struct Placed {
  const geom::Label* label;
  geom::ImagePoint at;
};

}  // namespace

int draw_edge_labels(int width, int height, std::vector<float>& rgb, const geom::Camera& camera,
                     const std::vector<geom::Label>& labels, std::vector<float>* alpha, const SurfaceDepth& depth,
                     double depth_tolerance) {
  if (labels.empty() || width <= 0 || height <= 0) return 0;
  const geom::CameraFrame frame = geom::camera_frame(camera);
  std::vector<Placed> placed;
  for (const geom::Label& label : labels) {
    const auto p = geom::project_to_image(camera, frame, width, height, label.point);
    // Behind the eye: an orthographic camera projects those too, but sees none of them.
    if (!p || !(p->depth > 0) || !(p->x >= 0 && p->x < width && p->y >= 0 && p->y < height)) continue;
    if (depth) {
      const double surface = depth(static_cast<int>(p->x), static_cast<int>(p->y));
      // As render::draw_lines hides lines (with the float depth's rounding).
      if (surface > 0 && p->depth > surface + depth_tolerance + 1e-4 * surface) continue;
    }
    placed.push_back({&label, *p});
  }
  std::stable_sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.at.depth > b.at.depth; });
  Canvas canvas(width, height, rgb);
  const bool has_alpha = alpha && alpha->size() == static_cast<std::size_t>(width) * height;
  for (const Placed& p : placed) {
    const int w = canvas.text_width(p.label->text) + 2 * kPad, h = Canvas::text_height() + 2 * kPad;
    // The box's top-left corner, centred on the point and then moved inside the image.
    const int x0 = std::clamp(static_cast<int>(std::lround(p.at.x - 0.5 * w)), 0, std::max(0, width - w));
    const int y0 = std::clamp(static_cast<int>(std::lround(p.at.y - 0.5 * h)), 0, std::max(0, height - h));
    canvas.rect(x0, y0, x0 + w - 1, y0 + h - 1, kBox, kBoxAlpha);
    const core::Rgb& c = p.label->colour;
    canvas.text(x0 + kPad, y0 + kPad, p.label->text,
                {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)});
    if (has_alpha)
      for (int y = y0; y < std::min(y0 + h, height); ++y)
        for (int x = x0; x < std::min(x0 + w, width); ++x) (*alpha)[static_cast<std::size_t>(y) * width + x] = 1;
  }
  return static_cast<int>(placed.size());
}

}  // namespace cs::report
