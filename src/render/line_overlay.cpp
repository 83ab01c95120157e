#include "cs/render/line_overlay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "segment_pixels.h"

namespace cs::render {

void draw_lines(Frame& frame, const geom::Camera& camera, const std::vector<geom::Polyline>& lines,
                const LineStyle& style) {
  const auto depth_channel = std::find(frame.aovs.begin(), frame.aovs.end(), Aov::Depth);
  if (depth_channel == frame.aovs.end()) throw std::invalid_argument("drawing lines needs the depth channel");
  const std::size_t dc = static_cast<std::size_t>(depth_channel - frame.aovs.begin());
  const geom::CameraFrame cf = geom::camera_frame(camera);
  const double half = 0.5 * style.width_px;
  // Per pixel the strongest coverage of any line and that line's colour, blended at the
  // end, so that the joints of a polyline are not drawn twice.
  std::vector<float> coverage(static_cast<std::size_t>(frame.width) * frame.height, 0.0f);
  std::vector<core::Rgb> colour(coverage.size());

  for (const geom::Polyline& line : lines)
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
      const auto a = geom::project_to_image(camera, cf, frame.width, frame.height, line.points[i]);
      const auto b = geom::project_to_image(camera, cf, frame.width, frame.height, line.points[i + 1]);
      if (!a || !b) continue;
      // Coverage falls from 1 to 0 over the pixel outside half the width.
      for_each_pixel_near(*a, *b, half + 0.5, frame.width, 0, frame.height, [&](int x, int y, double u, double offset) {
        const double c = std::clamp(half + 0.5 - offset, 0.0, 1.0);
        const float surface = frame.aov(x, y, dc);
        const double depth = a->depth + u * (b->depth - a->depth);
        if (surface > 0 && depth > surface + style.depth_tolerance + 1e-4 * surface) return;
        const std::size_t p = frame.pixel(x, y);
        if (c > coverage[p]) {
          coverage[p] = static_cast<float>(c);
          colour[p] = line.colour;
        }
      });
    }
  for (std::size_t p = 0; p < coverage.size(); ++p)
    for (int ch = 0; ch < 3; ++ch) {
      float& v = frame.rgb[3 * p + ch];
      v = static_cast<float>(v + coverage[p] * (colour[p][ch] - v));
    }
}

Frame render_with_lines(Renderer& renderer, const geom::Scene& scene, RenderSettings settings,
                        const LineStyle& style) {
  if (scene.lines.empty()) return renderer.render(scene, settings);
  const bool had_depth = std::find(settings.aovs.begin(), settings.aovs.end(), Aov::Depth) != settings.aovs.end();
  if (!had_depth) settings.aovs.push_back(Aov::Depth);
  Frame frame = renderer.render(scene, settings);
  draw_lines(frame, settings.camera, scene.lines, style);
  if (!had_depth) frame.drop_aov(Aov::Depth);
  return frame;
}

}  // namespace cs::render
