#include "gpu_params.h"

#include <cmath>

namespace cs::render::gl {
namespace {

static_assert(static_cast<int>(PatternFrame::Lock::None) == static_cast<int>(GpuPatternLock::none) &&
              static_cast<int>(PatternFrame::Lock::Perspective) == static_cast<int>(GpuPatternLock::perspective) &&
              static_cast<int>(PatternFrame::Lock::Orthographic) == static_cast<int>(GpuPatternLock::orthographic));

}  // namespace

GpuFrameParams pack_frame(const geom::Camera& c, const geom::CameraFrame& f, const PatternFrame& pattern, int width,
                          int height, double sample_x, double sample_y, double near, double far,
                          double aa_min_spacing_px) {
  GpuFrameParams g;
  const bool ortho = c.projection == geom::Projection::Orthographic;
  g.eye = v3(c.eye);
  g.right = v3(f.right);
  g.view_scale = static_cast<float>(ortho ? 0.5 * c.view_height : std::tan(0.5 * c.fov_y));
  g.up = v3(f.up);
  g.aspect = static_cast<float>(static_cast<double>(width) / height);
  g.back = v3(f.back);
  g.aa_spacing_px = static_cast<float>(aa_min_spacing_px);
  g.size = {static_cast<float>(width), static_cast<float>(height)};
  // Sample offsets from the pixel centre; the CPU's y runs down, the window's up.
  g.sample_offset = {static_cast<float>(sample_x - 0.5), static_cast<float>(0.5 - sample_y)};
  g.light = v3(pattern.light);
  g.near = static_cast<float>(near);
  g.pattern_eye = v3(pattern.eye);
  g.pattern_back = v3(pattern.back);
  g.far = static_cast<float>(far);
  g.pattern_up = v3(pattern.up);
  g.locked_silhouette = static_cast<float>(pattern.silhouette_threshold);
  return g;
}

}  // namespace cs::render::gl
