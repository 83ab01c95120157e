#include "view_options.h"

// All of CLI11 once in the library: the out-of-line parts (Formatter's and ConfigBase's
// vtables) its users need, the tests that link cs::cli without a main of their own too.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <cs/flow/integrate.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/iso_surface.h>
#include <cs/geom/scalar_volume.h>
#include <cs/io/atomic_write.h>
#include <cs/io/camera_json.h>
#include <cs/io/image_writers.h>
#include <cs/io/file_extension.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <cs/io/preset_json.h>
#include <cs/io/transfer_function_file.h>
#include <cs/io/volume_file.h>
#include <cs/render/line_overlay.h>
#include <cs/render/renderer.h>
#if CS_HAVE_UGRID
#include <cs/ugrid/surface_file.h>
#endif

#include "cad_options.h"
#include "cli_values.h"
#include "curve_options.h"
#include "flow_options.h"
#include "progress.h"
#include "volume_options.h"
#include "shading_options.h"

namespace cs::app {
namespace fs = std::filesystem;
namespace {


std::vector<render::Aov> parse_aovs(const std::string& list) {
  std::vector<render::Aov> out;
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');) {
    const auto a = render::aov_from_string(name);
    if (!a) throw std::invalid_argument("--aov: unknown channel '" + name + "' (" + join(render::aov_names()) + ")");
    out.push_back(*a);
  }
  if (out.empty()) throw std::invalid_argument("--aov: no channels given");
  return out;
}

// VTK PolyData surfaces (.vtp, legacy POLYDATA), read through the optional VTK module.
bool is_vtk_surface(const std::string& file) {
#if CS_HAVE_UGRID
  return ugrid::is_polydata_file(file);
#else
  return io::lower_extension(file) == ".vtp";
#endif
}

#if CS_HAVE_UGRID
ugrid::SurfaceWithVectors read_vtk_surface(const std::string& file, const std::string& array) {
  return ugrid::read_surface_with_vectors(file, array);
}
#else
struct NoSurface {
  geom::TriangleMesh mesh;
};
NoSurface read_vtk_surface(const std::string& file, const std::string&) {
  throw std::invalid_argument(file + ": VTK surfaces need VTK, and this cycleshade was built without it");
}
#endif

// A model file framed from the front-right-above, with --up (default y) as its up axis.
geom::Scene model_scene(const ViewOptions& o, const std::function<void(double)>& progress = {}) {
  if (!o.scene.empty()) throw std::invalid_argument("give either MODEL or --scene, not both");
  geom::Scene scene;
  scene.name = fs::path(o.model).stem().string();
  io::MeshImportOptions import;
  if (!(o.crease >= 0 && o.crease <= 180)) throw std::invalid_argument("--crease: must be between 0 and 180 degrees");
  import.crease = core::radians(o.crease);
  import.progress = progress;
  import.warning = [file = o.model](const std::string& w) {
    std::fprintf(stderr, "cycleshade: warning: %s: %s\n", file.c_str(), w.c_str());
  };
  if (o.edges != "none" && o.edges != "continuity")
    throw std::invalid_argument("--edges: expected none or continuity, got '" + o.edges + "'");
  if (is_cad_file(o.model)) {
    CadOptions cad = o.cad;
    cad.report = o.verbose || ::isatty(STDERR_FILENO);
    scene = load_cad_scene(o.model, cad, o.edges == "continuity");
  } else {
    if (o.edges != "none") throw std::invalid_argument("--edges: only CAD parts (STEP, IGES, BREP) have edges");
    if (o.exact_normals) throw std::invalid_argument("--exact-normals: only CAD parts (STEP, IGES, BREP) have exact normals");
    if (is_vtk_surface(o.model)) scene.meshes = {read_vtk_surface(o.model, "").mesh};
    else scene.meshes = io::import_meshes(o.model, import);
  }
  // CAD parts are modelled z-up (STEP, IGES, BREP); mesh files mostly y-up (glTF, OBJ).
  const core::Vec3 default_up = is_cad_file(o.model) ? core::Vec3{0, 0, 1} : core::Vec3{0, 1, 0};
  const core::Vec3 up = o.up.empty() ? default_up : parse_vec3("--up", o.up);
  const bool z_up = std::abs(up.z) > std::abs(up.y);
  scene.camera = geom::framing_camera(scene.bounds(), z_up ? core::Vec3{1.2, -1.6, 1.0} : core::Vec3{1.2, 1.0, 1.6},
                                      core::radians(40));
  scene.camera.up = up;
  return scene;
}

// Lines of the MODEL's own point vectors on its surface (--surface-vectors), over it.
geom::Scene surface_vector_scene(const ViewOptions& o, const FlowOptions& flow, geom::Scene scene) {
  if (!o.field.empty()) throw std::invalid_argument("--surface-vectors are the field: not with --field");
  if (!o.on_surface) throw std::invalid_argument("--surface-vectors go with --on-surface");
  if (!is_vtk_surface(o.model))
    throw std::invalid_argument("--surface-vectors: the MODEL must be a VTK surface with point vectors (.vtp, or .vtk POLYDATA)");
#if CS_HAVE_UGRID
  auto surface = ugrid::read_surface_with_vectors(o.model, o.surface_vectors);
  auto mesh = std::make_shared<geom::TriangleMesh>(surface.mesh);
  const flow::SurfaceField field(mesh, std::move(surface.vectors));
  std::vector<flow::FieldLine> lines = flow.trace_on(field, fs::path(o.model).stem().string() + ":" + surface.array);
  std::erase_if(lines, [](const flow::FieldLine& l) { return l.points.size() < 2; });
  scene.curve_colours = o.curves.colours(lines, nullptr);  // surface lines carry their speeds
  for (flow::FieldLine& line : lines) scene.curves.push_back(std::move(line.points));
#else
  (void)flow;
#endif
  return scene;
}

// The field lines of --field, as curves; with a MODEL, over its surfaces.
geom::Scene field_scene(const ViewOptions& o) {
  if (!o.scene.empty()) throw std::invalid_argument("--field goes with a MODEL or alone, not with --scene");
  geom::Scene scene;
  if (!o.model.empty()) scene = model_scene(o);
  FlowOptions flow = o.flow;
  if (o.seed >= 0) flow.seed = o.seed;
  flow.report_progress = o.verbose || ::isatty(STDERR_FILENO);
  if (!o.surface_vectors.empty()) return surface_vector_scene(o, flow, std::move(scene));
  const auto field = o.flow.field(o.field);
  if (o.on_surface && scene.meshes.empty())
    throw std::invalid_argument("--on-surface traces lines on a MODEL's surface: give one");
  std::vector<flow::FieldLine> lines = o.on_surface ? flow.trace_on_surface(*field, scene.meshes) : flow.trace(*field);
  std::erase_if(lines, [](const flow::FieldLine& l) { return l.points.size() < 2; });
  scene.curve_colours = o.curves.colours(lines, field.get());
  for (flow::FieldLine& line : lines) scene.curves.push_back(std::move(line.points));
  if (scene.curves.empty() && scene.meshes.empty())
    throw std::invalid_argument("--field " + o.field + ": no seed gave a line (all outside the domain or stagnant)");
  if (o.model.empty()) {
    scene.name = field->name();
    const geom::Bounds b = field->domain();
    scene.camera = geom::framing_camera(b, core::Vec3{1.2, -1.6, 1.0}, core::radians(40));
    scene.camera.up = core::Vec3{0, 0, 1};
  }
  return scene;
}

// A volume file (or raw samples) alone, framed like a CAD part, z up.
geom::Scene volume_scene(const ViewOptions& o) {
  if (!o.scene.empty()) throw std::invalid_argument("give either a volume or --scene, not both");
  geom::Scene scene;
  scene.name = fs::path(o.model).stem().string();
  o.volume.add_to_scene(scene, o.volume.load(o.model));
  scene.camera = geom::framing_camera(scene.bounds(), core::Vec3{1.2, -1.6, 1.0}, core::radians(40));
  scene.camera.up = o.up.empty() ? core::Vec3{0, 0, 1} : parse_vec3("--up", o.up);
  return scene;
}

bool is_volume(const std::string& model) {
  if (model.empty()) return false;
  if (io::is_volume_file(model)) return true;
  return io::lower_extension(model) == ".vtk" && io::legacy_vtk_dataset(model) == "STRUCTURED_POINTS";
}

geom::Scene scene_without_volume(const ViewOptions& o, const std::function<void(double)>& progress) {
  if (!o.field.empty() || !o.surface_vectors.empty()) return field_scene(o);
  if (is_volume(o.model) || (!o.model.empty() && !o.volume.raw_dims.empty())) return volume_scene(o);
  if (o.volume.mode != "iso" && o.volume_file.empty()) {  // an analytic volume by dvr or mip
    if (o.volume.samples < 2 || o.volume.samples > 1024) throw std::invalid_argument("--volume-samples: 2 to 1024");
    auto v = geom::analytic_volume(o.scene, o.volume.samples);
    if (!v) throw std::invalid_argument("--volume-mode " + o.volume.mode + " needs a volume: a file or --scene " +
                                        join(geom::analytic_volume_names()));
    geom::Scene scene;
    scene.name = o.scene;
    o.volume.add_to_scene(scene, std::make_shared<geom::ScalarVolume>(std::move(*v)));
    scene.camera = geom::framing_camera(scene.bounds(), core::Vec3{0.8, -1.4, 1.0}, core::radians(40));
    scene.camera.up = core::Vec3{0, 0, 1};
    return scene;
  }
  if (!o.model.empty()) return model_scene(o, progress);
  const std::string name = o.scene.empty() ? geom::kDefaultScene : o.scene;
  geom::SceneOptions so;
  geom::Imperfection type;
  if (o.study_type == "line") type = geom::Imperfection::Line;
  else if (o.study_type == "triangle") type = geom::Imperfection::Triangle;
  else throw std::invalid_argument("--study-type: expected line or triangle, got '" + o.study_type + "'");
  if (!(o.study_tilt > 0 && o.study_tilt < 90))
    throw std::invalid_argument("--study-tilt: must be between 0 and 90 degrees");
  if (o.seed >= 0) {
    so.study = geom::random_study_patch(type, core::radians(o.study_tilt), static_cast<std::uint64_t>(o.seed));
  } else {
    so.study.type = type;
    so.study.tilt = core::radians(o.study_tilt);
  }
  if (!o.study_at.empty()) {
    const auto [lat, lon] = parse_pair("--study-at", o.study_at);
    so.study.latitude = core::radians(lat);
    so.study.longitude = core::radians(lon);
  }
  if (o.study_orient) so.study.orientation = core::radians(*o.study_orient);
  so.iso = o.volume.iso;
  if (o.volume.samples < 2 || o.volume.samples > 1024) throw std::invalid_argument("--volume-samples: 2 to 1024");
  so.volume_samples = o.volume.samples;
  so.gradient = o.volume.gradient_filter();
  auto scene = geom::builtin_scene(name, so);
  if (!scene) {
    std::vector<std::string> names = geom::builtin_scene_names();
    for (const auto& v : geom::analytic_volume_names()) names.push_back(v);
    throw std::invalid_argument("--scene: unknown scene '" + name + "' (" + join(names) + ")");
  }
  return std::move(*scene);
}

}  // namespace

geom::Scene make_scene(const ViewOptions& o, const std::function<void(double)>& progress) {
  geom::Scene scene = scene_without_volume(o, progress);
  if (!o.volume_file.empty()) o.volume.add_to_scene(scene, o.volume.load(o.volume_file));
  return scene;
}

render::RenderSettings make_settings(const ViewOptions& o, const geom::Scene& scene) {
  render::RenderSettings s;
  std::tie(s.width, s.height) = parse_size("--size", o.size);
  s.spp = o.spp;
  s.camera = scene.camera;
  if (!o.camera_file.empty()) s.camera = io::read_camera_file(o.camera_file);
  if (!o.eye.empty()) s.camera.eye = parse_vec3("--eye", o.eye);
  if (!o.target.empty()) s.camera.target = parse_vec3("--target", o.target);
  if (!o.up.empty()) s.camera.up = parse_vec3("--up", o.up);
  if (o.fov && o.ortho) throw std::invalid_argument("--fov and --ortho exclude each other");
  if (o.fov) s.camera.fov_y = core::radians(*o.fov);
  if (o.ortho) {
    s.camera.projection = geom::Projection::Orthographic;
    s.camera.view_height = *o.ortho;
  }
  if (!o.light.empty()) s.light.direction = parse_vec3("--light", o.light);
  s.light.world_space = o.world_light;
  if (!o.lock_eye.empty()) {
    geom::Camera lock = s.camera;
    lock.eye = parse_vec3("--lock-eye", o.lock_eye);
    lock.target = o.lock_target.empty() ? s.camera.target : parse_vec3("--lock-target", o.lock_target);
    lock.up = o.lock_up.empty() ? s.camera.up : parse_vec3("--lock-up", o.lock_up);
    lock.projection = o.lock_ortho ? geom::Projection::Orthographic : geom::Projection::Perspective;
    s.pattern_camera = lock;
  } else if (!o.lock_target.empty() || !o.lock_up.empty() || o.lock_ortho) {
    throw std::invalid_argument("--lock-target, --lock-up and --lock-ortho need --lock-eye");
  }
  s.flat_normals = o.flat;
  o.curves.apply(s);
  // Lines on a surface lie in it: ahead of it in depth by their half width and a pixel.
  if (o.on_surface) s.curve_depth_bias_px = 0.5 * s.curve_width_px + 1;
  s.exact_normals = o.exact_normals;
  if (o.exact_normals && !scene.exact_normals)
    throw std::invalid_argument("--exact-normals: only CAD parts (STEP, IGES, BREP) have exact normals");
  if (o.aa != "on" && o.aa != "off") throw std::invalid_argument("--aa: expected on or off, got '" + o.aa + "'");
  s.aa = o.aa == "on";
  s.aa_min_spacing_px = o.aa_spacing;
  if (o.eval == "direct") s.eval = core::Eval::Direct;
  else if (o.eval == "lut") s.eval = core::Eval::Lut;
  else throw std::invalid_argument("--eval: expected lut or direct, got '" + o.eval + "'");
  s.shading = o.shading.resolve();
  if (!o.aov_list.empty()) s.aovs = parse_aovs(o.aov_list);
  if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
  return s;
}

// Edges lie on the faces; the tessellation may put a face up to two deflections in front.
render::LineStyle line_style(const geom::Scene& scene) {
  render::LineStyle style;
  style.depth_tolerance = 4e-3 * scene.bounds().radius();
  return style;
}

void add_view_options(CLI::App& cmd, ViewOptions& o) {
  cmd.add_option("MODEL", o.model,
                  "A mesh file (OBJ, STL, PLY, glTF, OFF, 3MF, ... through assimp), a CAD part (STEP, IGES, BREP "
                  "through Open CASCADE), a VTK surface (.vtp) or a volume (.nii, .nii.gz, .vti, .nrrd, .nhdr: its "
                  "isosurface)");
  cmd.add_option("--scene", o.scene, "Built-in scene: " + join(geom::builtin_scene_names()) +
                                           " (default " + geom::kDefaultScene + "); or the isosurface of a volume: " +
                                           join(geom::analytic_volume_names()));
  o.volume.add_to(cmd);
  cmd.add_option("--volume", o.volume_file,
                  "Add a volume (a file as for MODEL) to the scene, drawn by --volume-mode with the surfaces and lines");
  cmd.add_option("--size", o.size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd.add_option("--camera", o.camera_file,
                 "Camera from a JSON file (as cycleshade-view saves it); --eye, --target, --up, --fov, --ortho "
                 "override parts of it");
  cmd.add_option("--eye", o.eye, "Camera position x,y,z (world units; default frames the scene)");
  cmd.add_option("--target", o.target, "Point looked at x,y,z (world units)");
  cmd.add_option("--up", o.up, "Camera up vector x,y,z");
  cmd.add_option("--fov", o.fov, "Perspective: vertical field of view, degrees");
  cmd.add_option("--ortho", o.ortho, "Orthographic projection: view height in world units");
  cmd.add_option("--light", o.light,
                  "Direction towards the light x,y,z; camera space (x right, y up, z to the viewer) "
                  "unless --world-light; default 0.5,0.7,1 (top right)");
  cmd.add_flag("--world-light", o.world_light, "--light is in world space");
  cmd.add_option("--lock-eye", o.lock_eye,
                 "Lock patterns: shade the stripes as seen from this eye x,y,z (and its camera-relative "
                 "light), so they stay on the object while --eye moves");
  cmd.add_option("--lock-target", o.lock_target, "Lock patterns: the locked camera's target (default --target)");
  cmd.add_option("--lock-up", o.lock_up, "Lock patterns: the locked camera's up (default --up)");
  cmd.add_flag("--lock-ortho", o.lock_ortho, "Lock patterns: the locked camera is orthographic");
  cmd.add_option("--spp", o.spp, "Samples per pixel (1 .. 4096; the first at the pixel centre)")
      ->capture_default_str();
  cmd.add_flag("--flat", o.flat, "Meshes: flat (face) normals instead of interpolated ones");
  cmd.add_option("--crease", o.crease,
                  "Meshes without normals: crease angle of the computed smooth normals, degrees")
      ->capture_default_str();
  cmd.add_flag("--exact-normals", o.exact_normals,
                "CAD parts: shade every pixel with the exact surface normal at its hit, not interpolated "
                "vertex normals (cpu backend)");
  cmd.add_option("--edges", o.edges, "CAD parts: draw edges: none | continuity (G0 red, G1 yellow, G2 green, "
                                       "open blue, seam grey)")
      ->capture_default_str();
  cmd.add_option("--field", o.field,
                  "Draw field lines of a vector field (built in: abc, tornado, double-gyre, resolution-change; or a "
                  "field file) as shaded curves; seeding and integration as for `streamlines`");
  cmd.add_flag("--on-surface", o.on_surface,
                "Trace the --field's lines on the MODEL's surface (the field projected onto it)");
  cmd.add_option("--surface-vectors", o.surface_vectors,
                  "With --on-surface: follow the MODEL's own point vectors of this name (a VTK surface, .vtp or "
                  ".vtk POLYDATA) instead of a --field");
  o.curves.add_to(cmd);
  o.flow.add_to(cmd, false);
  o.cad.add_tessellation_to(cmd);
  o.cad.add_continuity_to(cmd);
  cmd.add_option("--aa", o.aa,
                  "Anti-aliasing of the patterns: on (coarser levels where stripes crowd) | off (the "
                  "unfiltered formulas)")
      ->capture_default_str();
  cmd.add_option("--aa-spacing", o.aa_spacing,
                  "With --aa on: the closest the maxima may come on screen, pixels (1 .. 1000)")
      ->capture_default_str();
  cmd.add_option("--eval", o.eval, "Mapping functions: direct (summed) or lut (tables)")->capture_default_str();
  cmd.add_option("--study-type", o.study_type, "Study scene: imperfection line | triangle")->capture_default_str();
  cmd.add_option("--study-at", o.study_at, "Study scene: patch centre LAT,LON in degrees");
  cmd.add_option("--study-orient", o.study_orient, "Study scene: patch rotation, degrees");
  cmd.add_option("--study-tilt", o.study_tilt, "Study scene: normal tilt in the patch, degrees")->capture_default_str();
  cmd.add_option("--seed", o.seed, "Study scene: draw the patch's place and orientation from this seed");
  o.shading.add_to(cmd);
}

}  // namespace cs::app
