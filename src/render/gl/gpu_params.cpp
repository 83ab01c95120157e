#include "gpu_params.h"

#include <cmath>

namespace cs::render::gl {
GpuFrameParams pack_frame(const geom::Camera& c, const geom::CameraFrame& f, const PatternFrame& pattern, int width,
                          int height, double sample_x, double sample_y, double near, double far,
                          double aa_min_spacing_px) {
  GpuFrameParams g;
  g.eye = v4(c.eye);
  g.right = v4(f.right);
  g.up = v4(f.up);
  g.back = v4(f.back);
  const bool ortho = c.projection == geom::Projection::Orthographic;
  g.projection = v4(ortho ? 1 : 0, ortho ? 0.5 * c.view_height : std::tan(0.5 * c.fov_y),
                    static_cast<double>(width) / height);
  // Sample offsets from the pixel centre; the CPU's y runs down, the window's up.
  g.viewport = v4(width, height, sample_x - 0.5, 0.5 - sample_y);
  g.light = v4(pattern.light);
  g.pattern_eye = v4(pattern.eye.x, pattern.eye.y, pattern.eye.z, static_cast<int>(pattern.lock));
  g.pattern_back = v4(pattern.back);
  g.pattern_up = v4(pattern.up.x, pattern.up.y, pattern.up.z, pattern.silhouette_threshold);
  g.depth_range = v4(near, far, aa_min_spacing_px);
  return g;
}

}  // namespace cs::render::gl
