#include "cs/scene/scene_request.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <cs/flow/integrate.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/iso_surface.h>
#include <cs/geom/scalar_volume.h>
#include <cs/geom/standard_view.h>
#include <cs/geom/view_fit.h>
#include <cs/io/camera_json.h>
#include <cs/io/grid_data.h>
#include <cs/io/io_error.h>
#include <cs/io/mesh_import.h>
#include <cs/render/aov.h>
#if CS_HAVE_UGRID
#include <cs/ugrid/surface_file.h>
#endif

#include "cs/scene/formats.h"
#include "cs/scene/values.h"

namespace cs::scene {
namespace fs = std::filesystem;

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

namespace {

// The reader of a MODEL file: the registry's, a legacy .vtk file's by its dataset.
Reader model_reader(const std::string& file) {
  const Format& f = identify(file);
  if (f.extensions.front() != ".vtk") return f.reader;
  const std::string dataset = io::legacy_vtk_dataset(file);
  if (dataset == "POLYDATA") return Reader::VtkSurface;
  if (dataset == "UNSTRUCTURED_GRID") return Reader::Unstructured;
  return Reader::Grid;  // STRUCTURED_POINTS; its reader names any other dataset
}

#if CS_HAVE_UGRID
ugrid::SurfaceWithVectors read_vtk_surface(const std::string& file, const std::string& array, const io::ReadPolicy& policy) {
  return ugrid::read_surface_with_vectors(file, array, policy);
}
#else
struct NoSurface {
  geom::TriangleMesh mesh;
  std::string array;
};
NoSurface read_vtk_surface(const std::string& file, const std::string&, const io::ReadPolicy&) {
  throw std::invalid_argument(file + ": VTK surfaces need VTK, and this cycleshade was built without it");
}
#endif

core::Vec3 up_or(const SceneRequest& o, const core::Vec3& fallback) {
  return o.up.empty() ? fallback : parse_vec3("--up", o.up);
}

// A model's up axis where --up gives none (docs/cli.md, --up). Drawn with flow (--field,
// --surface-vectors) the model lies in the field's coordinates, whatever its format, and CFD
// data is z up (OpenFOAM's and the other solvers' cases put gravity along -z and the ground
// at z = 0; fields alone are framed so). CAD parts are modelled z up (STEP, IGES, BREP).
// Other meshes alone keep y: glTF's by its specification, OBJ's by convention; STL and PLY
// say nothing (an STL header names the program that wrote it, not its axes).
core::Vec3 default_up(const SceneRequest& o, Reader reader) {
  if (!o.field.empty() || !o.surface_vectors.empty() || reader == Reader::Cad) return {0, 0, 1};
  return {0, 1, 0};
}

// A model file (a mesh, a CAD part, a VTK surface), with --up as its up axis, else default_up.
geom::Scene model_scene(const SceneRequest& o, Reader reader, Reporter& reporter) {
  if (!o.scene.empty()) throw std::invalid_argument("give either MODEL or --scene, not both");
  check_number("--crease", o.crease, inclusive(0, 180, "degrees"));
  if (o.edges != "none" && o.edges != "continuity")
    throw std::invalid_argument("--edges: expected none or continuity, got '" + o.edges + "'");
  if (o.edge_labels && o.edges != "continuity") throw std::invalid_argument("--edge-labels: goes with --edges continuity");
  if (reader != Reader::Cad) {
    if (o.edges != "none") throw std::invalid_argument("--edges: only CAD parts (STEP, IGES, BREP) have edges");
    if (o.exact_normals) throw std::invalid_argument("--exact-normals: only CAD parts (STEP, IGES, BREP) have exact normals");
  }
  geom::Scene scene;
  if (reader == Reader::Cad) {
    scene = load_cad_scene(o.model, o.cad, o.edges == "continuity", reporter, o.edge_labels, read_policy(o));
  } else if (reader == Reader::VtkSurface) {
    scene.meshes = {read_vtk_surface(o.model, "", read_policy(o)).mesh};
  } else if (reader == Reader::Mesh) {
    io::MeshImportOptions import;
    import.crease = core::radians(o.crease);
    import.progress = progress_of(reporter, "reading");
    import.warning = [&](const std::string& w) { reporter.message(Level::Warning, o.model + ": " + w); };
    import.policy = read_policy(o);
    scene.meshes = io::import_meshes(o.model, import);
  } else if (reader == Reader::Grid || reader == Reader::Nifti) {
    throw io::IoError(o.model, "is a volume, not a surface: give it as --volume " + o.model + " beside --field");
  } else {
    throw io::IoError(o.model, "is a vector field, not a surface: draw its lines with --field " + o.model);
  }
  scene.name = fs::path(o.model).stem().string();
  scene.camera = geom::model_camera(scene.bounds(), up_or(o, default_up(o, reader)));
  return scene;
}

// Lines of the MODEL's own point vectors on its surface (--surface-vectors), over it.
geom::Scene surface_vector_scene(const SceneRequest& o, const FlowRequest& flow, geom::Scene scene, Reporter& reporter) {
  if (!o.field.empty()) throw std::invalid_argument("--surface-vectors are the field: not with --field");
  if (!o.on_surface) throw std::invalid_argument("--surface-vectors go with --on-surface");
  if (o.model.empty() || model_reader(o.model) != Reader::VtkSurface)
    throw std::invalid_argument("--surface-vectors: the MODEL must be a VTK surface with point vectors (.vtp, or .vtk POLYDATA)");
#if CS_HAVE_UGRID
  auto surface = ugrid::read_surface_with_vectors(o.model, o.surface_vectors, read_policy(o));
  auto mesh = std::make_shared<geom::TriangleMesh>(surface.mesh);
  const flow::SurfaceField field(mesh, std::move(surface.vectors));
  std::vector<flow::FieldLine> lines = flow.trace_on(field, fs::path(o.model).stem().string() + ":" + surface.array, reporter);
  std::erase_if(lines, [](const flow::FieldLine& l) { return l.points.size() < 2; });
  scene.curve_colours = o.curves.colours(lines, nullptr, reporter, &scene.curve_key);  // surface lines carry their speeds
  for (flow::FieldLine& line : lines) scene.curves.push_back(std::move(line.points));
#else
  (void)flow, (void)reporter;
#endif
  return scene;
}

// The field lines of --field, as curves; with a MODEL, over its surfaces.
geom::Scene field_scene(const SceneRequest& o, Reporter& reporter) {
  if (!o.scene.empty()) throw std::invalid_argument("--field goes with a MODEL or alone, not with --scene");
  geom::Scene scene;
  if (!o.model.empty()) scene = model_scene(o, model_reader(o.model), reporter);
  FlowRequest flow = o.flow;
  if (o.seed >= 0) flow.seed = o.seed;
  if (!o.surface_vectors.empty()) return surface_vector_scene(o, flow, std::move(scene), reporter);
  const auto field = flow.field(o.field, reporter, read_policy(o));
  if (o.on_surface && scene.meshes.empty())
    throw std::invalid_argument("--on-surface traces lines on a MODEL's surface: give one");
  std::vector<flow::FieldLine> lines =
      o.on_surface ? flow.trace_on_surface(*field, scene.meshes, reporter) : flow.trace(*field, reporter);
  std::erase_if(lines, [](const flow::FieldLine& l) { return l.points.size() < 2; });
  scene.curve_colours = o.curves.colours(lines, field.get(), reporter, &scene.curve_key);
  for (flow::FieldLine& line : lines) scene.curves.push_back(std::move(line.points));
  if (scene.curves.empty() && scene.meshes.empty())
    throw std::invalid_argument("--field " + o.field + ": no seed gave a line (all outside the domain or stagnant)");
  if (o.model.empty()) {
    scene.name = field->name();
    scene.camera = geom::model_camera(field->domain(), core::Vec3{0, 0, 1});
  }
  return scene;
}

// A volume file (or raw samples) alone, framed like a CAD part, z up.
geom::Scene volume_scene(const SceneRequest& o, Reporter& reporter) {
  if (!o.scene.empty()) throw std::invalid_argument("give either a volume or --scene, not both");
  geom::Scene scene;
  scene.name = fs::path(o.model).stem().string();
  o.volume.add_to_scene(scene, o.volume.load(o.model, reporter, read_policy(o)), reporter);
  scene.camera = geom::model_camera(scene.bounds(), up_or(o, core::Vec3{0, 0, 1}));
  return scene;
}

// An analytic volume drawn by dvr or mip.
geom::Scene analytic_volume_scene(const SceneRequest& o, Reporter& reporter) {
  VolumeRequest::check_samples(o.volume.samples);
  auto v = geom::analytic_volume(o.scene, o.volume.samples);
  if (!v) throw std::invalid_argument("--volume-mode " + o.volume.mode + " needs a volume: a file or --scene " +
                                      join(geom::analytic_volume_names()));
  geom::Scene scene;
  scene.name = o.scene;
  o.volume.add_to_scene(scene, std::make_shared<geom::ScalarVolume>(std::move(*v)), reporter);
  scene.camera = geom::model_camera(scene.bounds(), core::Vec3{0, 0, 1});
  return scene;
}

geom::Scene builtin(const SceneRequest& o) {
  const std::string name = o.scene.empty() ? geom::kDefaultScene : o.scene;
  geom::SceneOptions so;
  geom::Imperfection type;
  if (o.study_type == "line") type = geom::Imperfection::Line;
  else if (o.study_type == "triangle") type = geom::Imperfection::Triangle;
  else throw std::invalid_argument("--study-type: expected line or triangle, got '" + o.study_type + "'");
  check_number("--study-tilt", o.study_tilt, exclusive(0, 90, "degrees"));
  if (o.study_orient) check_number("--study-orient", *o.study_orient, any_finite("degrees"));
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
  if (o.volume.iso) check_number("--iso", *o.volume.iso, any_finite());
  so.iso = o.volume.iso;
  VolumeRequest::check_samples(o.volume.samples);
  so.volume_samples = o.volume.samples;
  so.gradient = o.volume.gradient_filter();
  auto scene = geom::builtin_scene(name, so);
  if (!scene) {
    std::vector<std::string> names = geom::builtin_scene_names();
    for (const auto& v : geom::analytic_volume_names()) names.push_back(v);
    throw std::invalid_argument("--scene: unknown scene '" + name + "' (" + join(names) + ")");
  }
  scene->composed_camera = true;  // the paper's figures: render_settings keeps it
  return std::move(*scene);
}

geom::Scene scene_without_volume(const SceneRequest& o, Reporter& reporter) {
  if (!o.field.empty() || !o.surface_vectors.empty()) return field_scene(o, reporter);
  if (!o.model.empty() && !o.scene.empty()) throw std::invalid_argument("give either MODEL or --scene, not both");
  if (!o.model.empty() && !o.volume.raw_dims.empty()) return volume_scene(o, reporter);
  if (!o.model.empty()) {
    const Reader reader = model_reader(o.model);
    if (reader == Reader::Grid || reader == Reader::Nifti) return volume_scene(o, reporter);
    return model_scene(o, reader, reporter);
  }
  if (o.volume.mode != "iso" && o.volume_file.empty()) return analytic_volume_scene(o, reporter);
  return builtin(o);
}

}  // namespace

io::ReadPolicy read_policy(const SceneRequest& o) {
  io::ReadPolicy policy;
  if (!o.memory_budget.empty()) {
    try {
      policy.memory_budget = io::parse_memory_size(o.memory_budget);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--memory-budget: ") + e.what());
    }
  }
  policy.allow_external_files = o.allow_external_files;
  return policy;
}

geom::Scene load_scene(const SceneRequest& o, Reporter& reporter) {
  geom::Scene scene = scene_without_volume(o, reporter);
  if (!o.volume_file.empty()) {
    const Reader reader = o.volume.raw_dims.empty() ? model_reader(o.volume_file) : Reader::Grid;
    if (reader != Reader::Grid && reader != Reader::Nifti)
      throw io::IoError(o.volume_file, "--volume takes a volume (.nii, .nii.gz, .vti, .nrrd, .nhdr, .vtk STRUCTURED_POINTS)");
    o.volume.add_to_scene(scene, o.volume.load(o.volume_file, reporter, read_policy(o)), reporter);
  }
  return scene;
}

std::string output_stem(const SceneRequest& o) {
  if (!o.field.empty() && o.model.empty()) return o.field;
  if (!o.model.empty()) return fs::path(o.model).stem().string();
  return o.scene.empty() ? std::string(geom::kDefaultScene) : o.scene;
}

bool fits_first_view(const SceneRequest& o, const geom::Scene& scene) {
  return !scene.composed_camera && o.eye.empty() && o.camera_file.empty() && o.target.empty() && !o.ortho;
}

render::RenderSettings render_settings(const SceneRequest& o, const geom::Scene& scene) {
  render::RenderSettings s;
  std::tie(s.width, s.height) = parse_size("--size", o.size);
  if (o.quality != "draft" && o.quality != "final")
    throw std::invalid_argument("--quality: expected draft or final, got '" + o.quality + "'");
  // A final picture: enough samples that silhouettes, lines and fine stripes are smooth
  // (render_settings' users need not know --spp).
  check_count("--spp", o.spp, 1, render::kMaxSpp, "", "samples per pixel");
  s.spp = o.quality == "final" ? std::max(o.spp, 16) : o.spp;
  s.camera = scene.camera;
  if (!o.view.empty()) {
    if (!o.eye.empty() || !o.camera_file.empty())
      throw std::invalid_argument(std::string("--view and ") + (o.eye.empty() ? "--camera" : "--eye") +
                                  " exclude each other");
    const auto view = geom::standard_view_from_string(o.view);
    if (!view)
      throw std::invalid_argument("--view: unknown view '" + o.view + "' (" + geom::standard_view_names() + ")");
    // About --up where given (not every loader frames with it), else the model's own up.
    const core::Vec3 up = o.up.empty() ? scene.camera.up : parse_vec3("--up", o.up);
    s.camera = geom::standard_view_camera(scene.bounds(), up, *view);
  }
  if (!o.camera_file.empty()) s.camera = io::read_camera_file(o.camera_file);
  if (!o.eye.empty()) s.camera.eye = parse_vec3("--eye", o.eye);
  if (!o.target.empty()) s.camera.target = parse_vec3("--target", o.target);
  // With --view, --up was the axis the view was taken about (above).
  if (!o.up.empty() && o.view.empty()) s.camera.up = parse_vec3("--up", o.up);
  if (o.fov && o.ortho) throw std::invalid_argument("--fov and --ortho exclude each other");
  if (o.fov) {
    check_number("--fov", *o.fov, exclusive(0.1, 179, "degrees"), "field of view");
    s.camera.fov_y = core::radians(*o.fov);
  }
  if (o.ortho) {
    check_number("--ortho", *o.ortho, above(0, "world units"), "orthographic view height");
    s.camera.projection = geom::Projection::Orthographic;
    s.camera.view_height = *o.ortho;
  }
  if (fits_first_view(o, scene)) s.camera = geom::fitted_camera(s.camera, scene, static_cast<double>(s.width) / s.height);
  if (o.zoom) {
    check_number("--zoom", *o.zoom, inclusive(1e-3, 1e3), "", " (a factor: 2 shows the model twice as large)");
    s.camera.eye = s.camera.target + (s.camera.eye - s.camera.target) / *o.zoom;
    s.camera.view_height /= *o.zoom;
  }
  if (!o.background.empty()) s.background = background(o).colour;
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
  check_number("--aa-spacing", o.aa_spacing, inclusive(1, 1000, "pixels"), "anti-aliasing spacing");
  s.aa_min_spacing_px = o.aa_spacing;
  if (o.eval == "direct") s.eval = core::Eval::Direct;
  else if (o.eval == "lut") s.eval = core::Eval::Lut;
  else throw std::invalid_argument("--eval: expected lut or direct, got '" + o.eval + "'");
  s.shading = o.shading.resolve();
  s.analysis = o.analysis.params(o.shading.mode);
  if (!o.aov_list.empty()) s.aovs = parse_aovs(o.aov_list);
  // Edge labels behind the part are left out: the depth channel says where it is
  // (annotate() drops it again unless --aov asked for it).
  if (o.edge_labels && std::find(s.aovs.begin(), s.aovs.end(), render::Aov::Depth) == s.aovs.end())
    s.aovs.push_back(render::Aov::Depth);
  if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
  return s;
}

Background background(const SceneRequest& o) {
  Background b;
  const std::string& v = o.background;
  const auto bad = [&] {
    return std::invalid_argument("--background: expected r,g,b (each 0 to 1), #rrggbb, white, black or transparent, "
                                 "got '" + v + "'");
  };
  if (v.empty()) return b;
  if (v == "transparent") return {core::Rgb{0, 0, 0}, true};
  if (v == "white") return {core::Rgb{1, 1, 1}, false};
  if (v == "black") return {core::Rgb{0, 0, 0}, false};
  if (v.size() == 7 && v[0] == '#') {
    double c[3];
    for (int k = 0; k < 3; ++k) {
      const std::string hex = v.substr(1 + 2 * k, 2);
      if (hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) throw bad();
      c[k] = std::stoi(hex, nullptr, 16) / 255.0;
    }
    return {core::Rgb{c[0], c[1], c[2]}, false};
  }
  core::Vec3 c;
  try {
    c = parse_vec3("--background", v);
  } catch (const std::invalid_argument&) {
    throw bad();
  }
  for (int k = 0; k < 3; ++k)
    if (!(c[k] >= 0 && c[k] <= 1)) throw bad();
  return {core::Rgb{c.x, c.y, c.z}, false};
}

// Exact numbers (the shortest text that reads back as the same double), so that the options
// give the same image, not a nearly equal one.
std::string camera_arguments(const geom::Camera& c) {
  const auto vec = [](const core::Vec3& v) {
    return exact_number(v.x) + "," + exact_number(v.y) + "," + exact_number(v.z);
  };
  std::string text = "--eye " + vec(c.eye) + " --target " + vec(c.target) + " --up " + vec(c.up);
  if (c.projection == geom::Projection::Orthographic) return text + " --ortho " + exact_number(c.view_height);
  return text + " --fov " + exact_number(core::degrees(c.fov_y));
}

// Edges lie on the faces; the tessellation may put a face up to two deflections in front.
render::LineStyle line_style(const geom::Scene& scene) {
  render::LineStyle style;
  style.depth_tolerance = 4e-3 * scene.bounds().radius();
  return style;
}

}  // namespace cs::scene
