#include "cs/render/render_settings.h"

#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

namespace cs::render {

std::size_t frame_bytes(const RenderSettings& s) {
  const std::size_t pixels = static_cast<std::size_t>(std::max(s.width, 0)) * std::max(s.height, 0);
  return pixels * (3 + s.aovs.size()) * sizeof(float);
}

std::string validate(const RenderSettings& s) {
  if (s.width <= 0 || s.height <= 0) {
    std::ostringstream m;
    m << "image size must be positive, got " << s.width << "x" << s.height;
    return m.str();
  }
  if (frame_bytes(s) > kFrameBudgetBytes) {
    std::ostringstream m;
    m << "image size " << s.width << "x" << s.height << " needs "
      << frame_bytes(s) / (1 << 20) << " MiB, over the budget of "
      << kFrameBudgetBytes / (1 << 20) << " MiB";
    return m.str();
  }
  if (s.spp < 1 || s.spp > kMaxSpp)
    return "samples per pixel must be between 1 and " + std::to_string(kMaxSpp) + ", got " +
           std::to_string(s.spp);
  const core::Vec3& l = s.light.direction;
  if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z))
    return "light direction must be finite";
  if (glm::length(l) < 1e-12) return "light direction is the zero vector";
  if (!(s.aa_min_spacing_px >= 1 && s.aa_min_spacing_px <= 1000))
    return "anti-aliasing spacing must be between 1 and 1000 pixels";
  if (!(s.curve_width_px >= 0.5 && s.curve_width_px <= 100)) return "curve width must be between 0.5 and 100 pixels";
  if (!(s.curve_halo_px >= 0 && s.curve_halo_px <= 50)) return "curve halo width must be between 0 and 50 pixels";
  if (!(s.curve_halo_gap >= 0) || !std::isfinite(s.curve_halo_gap)) return "curve halo gap must be 0 or positive";
  if (!(s.curve_depth_bias_px >= 0 && s.curve_depth_bias_px <= 100)) return "curve depth bias must be between 0 and 100 pixels";
  if (s.flat_normals && s.exact_normals) return "flat normals and exact normals exclude each other";
  if (auto e = geom::validate(s.camera); !e.empty()) return e;
  if (s.pattern_camera)
    if (auto e = geom::validate(*s.pattern_camera); !e.empty()) return "pattern camera: " + e;
  if (auto e = core::validate(s.analysis); !e.empty()) return e;
  return core::validate(s.shading);
}

core::Vec3 world_light(const Light& light, const geom::CameraFrame& frame) {
  const core::Vec3 d = glm::normalize(light.direction);
  return light.world_space ? d : glm::normalize(frame.to_world(d));
}

PatternFrame pattern_frame(const RenderSettings& s) {
  PatternFrame p;
  const geom::Camera& c = s.pattern_camera ? *s.pattern_camera : s.camera;
  const geom::CameraFrame f = geom::camera_frame(c);
  p.up = f.up;
  p.light = world_light(s.light, f);
  if (!s.pattern_camera) return p;
  p.lock = c.projection == geom::Projection::Orthographic ? PatternFrame::Lock::Orthographic
                                                          : PatternFrame::Lock::Perspective;
  p.eye = c.eye, p.back = f.back;
  if (s.shading.silhouette.enabled) p.silhouette_threshold = s.shading.silhouette.threshold;
  return p;
}

core::ShadingParams pattern_shading(const RenderSettings& s) {
  core::ShadingParams p = s.shading;
  if (s.pattern_camera) p.silhouette.enabled = false;
  return p;
}

double curve_halo_gap(const RenderSettings& s, const geom::Scene& scene) {
  if (s.curve_halo_gap > 0) return s.curve_halo_gap;
  const geom::Bounds b = scene.bounds();
  return 0.02 * glm::length(b.hi - b.lo);
}

}  // namespace cs::render
