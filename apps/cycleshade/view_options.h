#pragma once
// The options that say what to draw and how (scene, camera, light, shading, lines,
// volumes), shared by `cycleshade render` and `cycleshade-view`, and the scene and render
// settings they make.
#include <functional>
#include <optional>
#include <string>

#include <CLI/App.hpp>

#include <cs/geom/scene.h>
#include <cs/render/line_overlay.h>
#include <cs/render/render_settings.h>

#include "cad_options.h"
#include "curve_options.h"
#include "flow_options.h"
#include "shading_options.h"
#include "volume_options.h"

namespace cs::app {

// What to draw and how, as `render` and `cycleshade-view` take it on the command line.
struct ViewOptions {
  std::string model, scene, aov_list, size = "800x600", aa = "on";
  double aa_spacing = 8.0;
  double crease = 40.0;
  std::string camera_file;  // --camera: a camera saved as JSON (the viewer's "save camera")
  std::string eye, target, up, light, eval = "direct";
  std::string lock_eye, lock_target, lock_up;  // lock patterns: the camera they are shaded from
  bool lock_ortho = false;
  std::optional<double> fov, ortho;  // only when given, so a NaN reaches validation
  bool world_light = false, flat = false, verbose = false, exact_normals = false;
  std::string edges = "none";
  CadOptions cad;
  std::string field;
  VolumeOptions volume;
  std::string volume_file;  // --volume: a volume added to the scene
  bool on_surface = false;  // field lines traced on the MODEL's surface
  std::string surface_vectors;  // ... following the MODEL's own point vectors of this name
  CurveOptions curves;
  FlowOptions flow;
  int spp = 1;
  std::string study_type = "line", study_at;
  std::optional<double> study_orient;
  double study_tilt = 4.0;
  long long seed = -1;
  ShadingOptions shading;
};

// Registers MODEL and the options of ViewOptions but --aov (which `render` adds).
void add_view_options(CLI::App& cmd, ViewOptions& o);
// The scene (with --volume's volume added); throws std::invalid_argument or IoError.
// `progress` is told the fraction done where the reader knows it (mesh files), else never.
[[nodiscard]] geom::Scene make_scene(const ViewOptions& o, const std::function<void(double)>& progress = {});
[[nodiscard]] render::RenderSettings make_settings(const ViewOptions& o, const geom::Scene& scene);
// How CAD edges are drawn over the image.
[[nodiscard]] render::LineStyle line_style(const geom::Scene& scene);

}  // namespace cs::app
