#pragma once
// Everything a renderer needs besides the scene.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <cs/core/analysis.h>
#include <cs/core/shading_model.h>
#include <cs/geom/camera.h>
#include <cs/geom/scene.h>

#include "cs/render/aov.h"

namespace cs::render {

struct Light {
  core::Vec3 direction{0.5, 0.7, 1.0};  // towards the light (any length > 0)
  bool world_space = false;  // false: camera space (x right, y up, z towards the viewer)
};

struct RenderSettings {
  int width = 800, height = 600;
  int spp = 1;  // samples per pixel; the first at the pixel centre
  geom::Camera camera;
  // Lock patterns (Alias' "lock texture", Rhino's static zebra): the patterns are shaded with
  // this camera's view vectors, image up and camera-relative light instead of `camera`'s, so
  // the stripes stay on the object while the view turns. Empty: the camera's own.
  std::optional<geom::Camera> pattern_camera;
  Light light;
  core::ShadingParams shading;
  core::Eval eval = core::Eval::Direct;
  bool flat_normals = false;
  // Meshes with exact normals behind them (CAD faces): shade every pixel with the exact
  // surface normal at its hit instead of the interpolated vertex normals (cpu backend).
  bool exact_normals = false;
  // Anti-aliasing of the patterns (spec section 4): each pixel takes its level of the
  // hierarchy from the screen-space rate of its pattern arguments, so that maxima stay at
  // least `aa_min_spacing_px` pixels apart. Off: the unfiltered formulas.
  bool aa = true;
  double aa_min_spacing_px = 8.0;  // meshes: the face normal instead of interpolated vertex normals
  double curve_width_px = 2.0;  // the ribbons the scene's curves are drawn as
  // Depth-aware halos (off at 0): a band this many pixels wide around each curve, in the
  // background colour, hides the curves that pass more than `curve_halo_gap` (world units;
  // 0: 2% of the scene's diagonal) behind it, so dense bundles stay readable while curves
  // that touch in depth join without a gap.
  double curve_halo_px = 0;
  double curve_halo_gap = 0;
  // Curves drawn on a surface (flow on surfaces) lie in it: they are moved this many pixels'
  // worth towards the viewer in depth, so the surface they lie on does not hide them.
  double curve_depth_bias_px = 0;
  core::Rgb background{0.16, 0.17, 0.2};  // dark, so that bright surfaces stand out
  // A curvature or draft map instead of the shading (kind None: the shading). Curvature
  // comes from the analytic surfaces' closed forms, CAD faces' B-rep (where the scene has
  // exact normals) and the meshes' per-vertex tensors (estimated when a mesh has none).
  core::AnalysisParams analysis;
  std::vector<Aov> aovs;
  // Called with the fraction done (0..1) from worker threads, at most once per row; may be empty.
  std::function<void(double)> progress;
};

// The halo's depth gap in world units for `scene` (RenderSettings::curve_halo_gap).
[[nodiscard]] double curve_halo_gap(const RenderSettings& s, const geom::Scene& scene);

// Bytes a frame of these settings takes (colour and AOVs, float32).
[[nodiscard]] std::size_t frame_bytes(const RenderSettings& s);
// The most a frame may take: 4 GiB.
inline constexpr std::size_t kFrameBudgetBytes = std::size_t{4} << 30;
inline constexpr int kMaxSpp = 4096;

// Empty if the settings can be rendered, else one line naming the first problem.
[[nodiscard]] std::string validate(const RenderSettings& s);

// The light direction in world space, unit length, for a camera frame.
[[nodiscard]] core::Vec3 world_light(const Light& light, const geom::CameraFrame& frame);

// What the patterns are shaded with (RenderSettings::pattern_camera): the camera's view
// vector, image up and light, or the locked camera's.
struct PatternFrame {
  enum class Lock { None, Perspective, Orthographic } lock = Lock::None;
  core::Vec3 eye{0}, back{0, 0, 1};  // the locked camera's
  core::Vec3 up{0, 1, 0}, light{0, 0, 1};  // world, unit
  // Silhouettes stay where the real view grazes: with patterns locked the renderers draw
  // them where N.V (the camera's V) < this (0: none), and the model's own are off.
  double silhouette_threshold = 0;

  // V at `point`, seen along `dir` by the camera: -dir, or towards the locked eye.
  [[nodiscard]] core::Vec3 view(const core::Vec3& point, const core::Vec3& dir) const {
    if (lock == Lock::None) return -dir;
    return lock == Lock::Orthographic ? back : glm::normalize(eye - point);
  }
};
[[nodiscard]] PatternFrame pattern_frame(const RenderSettings& s);
// The parameters the renderers shade with: s.shading, its silhouettes off while locked.
[[nodiscard]] core::ShadingParams pattern_shading(const RenderSettings& s);

}  // namespace cs::render
