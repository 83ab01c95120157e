#pragma once
// What to draw and how, as plain data: the scene (a model file, a built-in scene, a
// volume, a field and its lines), the camera and light, the shading and the render
// settings. The command line, the viewer and the Python module fill one in (their names
// and help come from option_table.h); load_scene makes the scene, render_settings the
// settings. Every field is as the user gave it (degrees, "x,y,z" text): validated when used.
#include <optional>
#include <string>

#include <cs/geom/scene.h>
#include <cs/io/read_policy.h>
#include <cs/render/line_overlay.h>
#include <cs/render/render_settings.h>

#include "cs/scene/analysis_request.h"
#include "cs/scene/cad_request.h"
#include "cs/scene/curve_request.h"
#include "cs/scene/flow_request.h"
#include "cs/scene/reporter.h"
#include "cs/scene/shading_request.h"
#include "cs/scene/volume_request.h"

namespace cs::scene {

struct SceneRequest {
  std::string model, scene, aov_list, size = "800x600", aa = "on";
  double aa_spacing = 8.0;
  double crease = 40.0;
  std::string memory_budget;          // --memory-budget: "4G"; empty: io::default_memory_budget()
  bool allow_external_files = false;  // --allow-external-files: a model may refer to files outside its folder
  std::string camera_file;  // --camera: a camera saved as JSON (the viewer's "save camera")
  std::string eye, target, up, light, eval = "direct";
  std::string lock_eye, lock_target, lock_up;  // lock patterns: the camera they are shaded from
  bool lock_ortho = false;
  std::optional<double> fov, ortho;  // only when given, so a NaN reaches validation
  std::string background;            // --background: empty (the renderer's dark grey), a colour, or "transparent"
  std::string view;                  // --view: a standard view (geom::StandardView) instead of the first view
  std::optional<double> zoom;        // --zoom: the view this much nearer (2: the model twice as large)
  bool world_light = false, flat = false, verbose = false, exact_normals = false;
  std::string edges = "none";
  bool edge_labels = false;  // --edge-labels: with edges = continuity, each edge's number in the image
  CadRequest cad;
  std::string field;
  VolumeRequest volume;
  std::string volume_file;  // --volume: a volume added to the scene
  bool on_surface = false;  // field lines traced on the MODEL's surface
  std::string surface_vectors;  // ... following the MODEL's own point vectors of this name
  CurveRequest curves;
  FlowRequest flow;
  int spp = 1;
  std::string quality = "draft";  // final: at least 16 samples per pixel (a picture for a report)
  std::string study_type = "line", study_at;
  std::optional<double> study_orient;
  double study_tilt = 4.0;
  long long seed = -1;
  ShadingRequest shading;
  AnalysisRequest analysis;  // with --mode curvature or draft
};

// The scene (with --volume's volume added), framed by geom::model_camera. Warnings, notes
// and progress go to `reporter`; throws std::invalid_argument (a bad option, named),
// io::IoError (a file, named) or Cancelled.
[[nodiscard]] geom::Scene load_scene(const SceneRequest& request, Reporter& reporter = silent());
// What the readers may do for this request (--memory-budget, --allow-external-files); throws
// std::invalid_argument naming the option.
[[nodiscard]] io::ReadPolicy read_policy(const SceneRequest& request);
// The render settings for `scene`; throws std::invalid_argument naming the option.
[[nodiscard]] render::RenderSettings render_settings(const SceneRequest& request, const geom::Scene& scene);
// --background: "r,g,b" (each 0..1), "#rrggbb", "white", "black" or "transparent" (the
// colour is then black, and the image is made with render::render_transparent). Throws
// std::invalid_argument naming the option and what it accepts.
struct Background {
  core::Rgb colour{0.16, 0.17, 0.2};  // RenderSettings' own
  bool transparent = false;
};
[[nodiscard]] Background background(const SceneRequest& request);
// The camera as the options that reproduce it exactly ("--eye X,Y,Z --target X,Y,Z --up
// X,Y,Z --fov DEGREES", or --ortho HEIGHT), for `render -v`.
[[nodiscard]] std::string camera_arguments(const geom::Camera& camera);
// How CAD edges are drawn over the image.
[[nodiscard]] render::LineStyle line_style(const geom::Scene& scene);
// Whether render_settings frames the first view (or --view) by what is drawn, for the
// image's aspect (geom::fitted_camera): not for a built-in scene's composed camera, nor
// where --eye, --camera, --target or an --ortho height says where to look.
[[nodiscard]] bool fits_first_view(const SceneRequest& o, const geom::Scene& scene);
// The channels of an --aov list ("depth,normal"); throws std::invalid_argument naming an
// unknown one.
[[nodiscard]] std::vector<render::Aov> parse_aovs(const std::string& list);
// The file name a render of `request` is saved under by default, without extension: the
// model's or field's stem, or the scene's name.
[[nodiscard]] std::string output_stem(const SceneRequest& request);

}  // namespace cs::scene
