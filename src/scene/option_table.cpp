#include "cs/scene/option_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include <cs/core/colour_map.h>
#include <cs/core/presets.h>
#include <cs/geom/builtin_scenes.h>
#include <cs/geom/transfer_function.h>
#include <cs/render/aov.h>

#include "cs/scene/values.h"

namespace cs::scene {
namespace {

// A captureless lambda that points at one member of a request.
#define CS_FIELD(member) [](SceneRequest& r) -> Field { return &r.member; }

std::vector<Option> make_table() {
  const std::string presets = join(core::preset_names());
  std::vector<std::string> volumes = geom::analytic_volume_names();
  using G = Group;
  using F = Form;
  return {
      {"MODEL", G::Scene,
       "A mesh file (OBJ, STL, PLY, glTF, OFF, 3MF, ... through assimp), a CAD part (STEP, IGES, BREP through Open "
       "CASCADE), a VTK surface (.vtp) or a volume (.nii, .nii.gz, .vti, .nrrd, .nhdr: its isosurface)",
       CS_FIELD(model)},
      {"--scene", G::Scene,
       "Built-in scene: " + join(geom::builtin_scene_names()) + " (default " + geom::kDefaultScene +
           "); or the isosurface of a volume: " + join(volumes),
       CS_FIELD(scene)},
      {"--volume-mode", G::Volume,
       "Volumes: iso (the isosurface) | dvr (direct volume rendering) | mip (maximum intensity projection)",
       CS_FIELD(volume.mode)},
      {"--iso", G::Volume,
       "Volumes: the isosurface's value (default: the middle of a file's range; 0.5 for marschner-lobb, 0 for the SDFs)",
       CS_FIELD(volume.iso)},
      {"--volume-samples", G::Volume, "Analytic volumes: samples an axis", CS_FIELD(volume.samples)},
      {"--tf", G::Volume,
       "dvr, mip: transfer function: " + join(geom::TransferFunction::preset_names()) +
           ", or a JSON file (ours, or a ParaView colour map)",
       CS_FIELD(volume.tf)},
      {"--tf-window", G::Volume, "dvr, mip: lo,hi the transfer function spans (default: the volume's range)",
       CS_FIELD(volume.tf_window), F::Pair},
      {"--volume-step", G::Volume, "dvr, mip: voxels between samples along a ray", CS_FIELD(volume.step)},
      {"--gradient-ramp", G::Volume,
       "dvr: samples are shaded from gradient lo to full at hi (per voxel, as a share of the transfer window; default "
       "0.002,0.02); below lo they show the transfer colour unshaded, so noise does not sparkle",
       CS_FIELD(volume.gradient_ramp), F::Pair},
      {"--gradient", G::Volume,
       "Volumes: the shading normal's gradient: central (differences on the fly) | central-precomputed (stored, 12 "
       "bytes a sample) | sobel (3x3x3 Sobel, stored: smoother on noisy scans)",
       CS_FIELD(volume.gradient)},
      {"--raw-dims", G::Volume, "MODEL is raw samples: NXxNYxNZ (then --raw-type, --raw-spacing, ...)",
       CS_FIELD(volume.raw_dims), F::Dims},
      {"--raw-type", G::Volume, "Raw: int8 uint8 int16 uint16 int32 uint32 float32 float64", CS_FIELD(volume.raw_type)},
      {"--raw-spacing", G::Volume, "Raw: voxel size x,y,z (default 1,1,1)", CS_FIELD(volume.raw_spacing), F::Vec3},
      {"--raw-origin", G::Volume, "Raw: the first voxel's position x,y,z (default 0,0,0)", CS_FIELD(volume.raw_origin),
       F::Vec3},
      {"--raw-endian", G::Volume, "Raw: little | big", CS_FIELD(volume.raw_endian)},
      {"--raw-offset", G::Volume, "Raw: header bytes to skip", CS_FIELD(volume.raw_offset)},
      {"--volume", G::Scene,
       "Add a volume (a file as for MODEL) to the scene, drawn by --volume-mode with the surfaces and lines",
       CS_FIELD(volume_file)},
      {"--size", G::Render, "Image size WIDTHxHEIGHT in pixels", CS_FIELD(size), F::Size},
      {"--background", G::Render,
       "Background: r,g,b (each 0 to 1), #rrggbb, white, black, or transparent (a PNG with alpha; twice the "
       "render time); default dark grey",
       CS_FIELD(background)},
      {"--camera", G::Camera,
       "Camera from a JSON file (as cycleshade-view saves it); --eye, --target, --up, --fov, --ortho override parts "
       "of it",
       CS_FIELD(camera_file)},
      {"--eye", G::Camera, "Camera position x,y,z (world units; default frames the scene)", CS_FIELD(eye), F::Vec3},
      {"--target", G::Camera, "Point looked at x,y,z (world units)", CS_FIELD(target), F::Vec3},
      {"--up", G::Camera, "Camera up vector x,y,z", CS_FIELD(up), F::Vec3},
      {"--view", G::Camera,
       "A standard view of the model instead of the first one: front, top, side or iso (relative to the model's up "
       "axis; not with --eye or --camera)",
       CS_FIELD(view)},
      {"--zoom", G::Camera, "Bring the view this much nearer (2: the model twice as large, 0.5: half)", CS_FIELD(zoom)},
      {"--fov", G::Camera, "Perspective: vertical field of view, degrees", CS_FIELD(fov)},
      {"--ortho", G::Camera, "Orthographic projection: view height in world units", CS_FIELD(ortho)},
      {"--light", G::Camera,
       "Direction towards the light x,y,z; camera space (x right, y up, z to the viewer) unless --world-light; "
       "default 0.5,0.7,1 (top right)",
       CS_FIELD(light), F::Vec3},
      {"--world-light", G::Camera, "--light is in world space", CS_FIELD(world_light)},
      {"--lock-eye", G::Camera,
       "Lock patterns: shade the stripes as seen from this eye x,y,z (and its camera-relative light), so they stay "
       "on the object while --eye moves",
       CS_FIELD(lock_eye), F::Vec3},
      {"--lock-target", G::Camera, "Lock patterns: the locked camera's target (default --target)",
       CS_FIELD(lock_target), F::Vec3},
      {"--lock-up", G::Camera, "Lock patterns: the locked camera's up (default --up)", CS_FIELD(lock_up), F::Vec3},
      {"--lock-ortho", G::Camera, "Lock patterns: the locked camera is orthographic", CS_FIELD(lock_ortho)},
      {"--spp", G::Render, "Samples per pixel (1 .. 4096; the first at the pixel centre)", CS_FIELD(spp)},
      {"--quality", G::Render,
       "draft | final: a picture for a report, at least 16 samples per pixel (anti-aliased silhouettes, stripes, "
       "edges and field lines)",
       CS_FIELD(quality)},
      {"--flat", G::Render, "Meshes: flat (face) normals instead of interpolated ones", CS_FIELD(flat)},
      {"--crease", G::Scene, "Meshes without normals: crease angle of the computed smooth normals, degrees",
       CS_FIELD(crease)},
      {"--memory-budget", G::Files,
       "The most memory a file's data may take, e.g. 4G or 512M (default: half the machine's memory); a file whose "
       "header claims more is refused before it is read",
       CS_FIELD(memory_budget)},
      {"--allow-external-files", G::Files,
       "Let a model read the files it refers to outside its own folder (glTF buffers, OBJ mtllib, NRRD data files, "
       ".pvd members); refused by default",
       CS_FIELD(allow_external_files)},
      {"--exact-normals", G::Render,
       "CAD parts: shade every pixel with the exact surface normal at its hit, not interpolated vertex normals (cpu "
       "backend)",
       CS_FIELD(exact_normals)},
      {"--edges", G::Scene,
       "CAD parts: draw edges: none | continuity (G0 red, G1 yellow, G2 green, open blue, seam grey)",
       CS_FIELD(edges)},
      {"--edge-labels", G::Scene,
       "CAD parts with --edges continuity: write each edge's number (as `continuity` lists it) at its midpoint, in "
       "its colour (render)",
       CS_FIELD(edge_labels)},
      {"--field", G::Scene,
       "Draw field lines of a vector field (built in: abc, tornado, double-gyre, resolution-change; or a field file) "
       "as shaded curves; seeding and integration as for `streamlines`",
       CS_FIELD(field)},
      {"--on-surface", G::Scene, "Trace the --field's lines on the MODEL's surface (the field projected onto it)",
       CS_FIELD(on_surface)},
      {"--surface-vectors", G::Scene,
       "With --on-surface: follow the MODEL's own point vectors of this name (a VTK surface, .vtp or .vtk POLYDATA) "
       "instead of a --field",
       CS_FIELD(surface_vectors)},
      {"--curve-width", G::Curves, "Width of the drawn field lines, pixels", CS_FIELD(curves.width)},
      {"--halo", G::Curves, "Depth-aware halos this many pixels wide around field lines (0: none)",
       CS_FIELD(curves.halo)},
      {"--halo-gap", G::Curves, "Halos hide lines this far behind (world units; default 2% of the scene)",
       CS_FIELD(curves.halo_gap)},
      {"--colour-by", G::Curves, "Colour field lines by: none | speed | time", CS_FIELD(curves.colour_by)},
      {"--colour-map", G::Curves, "Colour map: " + join(core::ColourMap::names()), CS_FIELD(curves.colour_map)},
      {"--colour-range", G::Curves, "lo,hi the colour map spans (default: the lines' range)",
       CS_FIELD(curves.colour_range), F::Pair},
      {"--seeds", G::Flow, "Seed points, a CSV file of x,y,z lines", CS_FIELD(flow.seeds_file)},
      {"--rake", G::Flow, "Seeds on a line: x,y,z:x,y,z:N", CS_FIELD(flow.rake)},
      {"--plane", G::Flow, "Seeds on a plane grid: origin x,y,z : edge u x,y,z : edge v x,y,z : NUxNV",
       CS_FIELD(flow.plane)},
      {"--random", G::Flow, "N random seeds in the field's domain (default 100 when no other seeds)",
       CS_FIELD(flow.random)},
      {"--integrator", G::Flow, "rk4 (fixed step) | rk45 (Dormand-Prince, error control)", CS_FIELD(flow.integrator)},
      {"--step", G::Flow, "RK4 step / RK45 first step, time units (default: 1/200 of the domain at the seed's speed)",
       CS_FIELD(flow.step)},
      {"--tolerance", G::Flow, "RK45: position error per step (default 1e-6 of the domain's diagonal)",
       CS_FIELD(flow.tolerance)},
      {"--max-length", G::Flow, "Longest line per direction (default 4 diagonals)", CS_FIELD(flow.max_length)},
      {"--max-steps", G::Flow, "Most steps per direction", CS_FIELD(flow.max_steps)},
      {"--direction", G::Flow, "forward | backward | both", CS_FIELD(flow.direction)},
      {"--pathlines", G::Flow, "Pathlines of an unsteady field from --t0 to --t1 (else streamlines at --t0)",
       CS_FIELD(flow.pathlines)},
      {"--even", G::Flow, "Evenly spaced streamlines this far apart (Jobard-Lefer in 3D), seeded by the program",
       CS_FIELD(flow.even)},
      {"--streaklines", G::Flow,
       "Streaklines: N particles released at each seed from --t0 to --t1, where they are at --t1",
       CS_FIELD(flow.streaklines)},
      {"--t0", G::Flow, "Start time (default 0, or a time series' first time)", CS_FIELD(flow.t0)},
      {"--t1", G::Flow, "Pathlines: end time (default 10, or a time series' last time)", CS_FIELD(flow.t1)},
      {"--array", G::Flow, "The field's vector array in a .vtu (default: its active vectors)", CS_FIELD(flow.array)},
      {"--resample", G::Flow,
       "Unstructured grids: trace on a regular NXxNYxNZ resampling (faster) instead of the cells",
       CS_FIELD(flow.resample), F::Dims},
      {"--time-step", G::Flow, "Numbered field files (U_###.vti): time between step numbers",
       CS_FIELD(flow.time_step)},
      {"--deflection", G::Cad,
       "CAD: largest distance of a triangle from its face, model units (default 0.1% of the part's bounding-box "
       "diagonal)",
       CS_FIELD(cad.deflection)},
      {"--angular-deflection", G::Cad, "CAD: largest angle between neighbouring vertex normals on a face, degrees",
       CS_FIELD(cad.angular_deflection)},
      {"--g1-angle", G::Continuity, "Continuity: normals closer than this are tangent (G1), degrees",
       CS_FIELD(cad.g1_angle)},
      {"--g2-curvature", G::Continuity, "Continuity: a normal-curvature jump below this is continuous (G2), percent",
       CS_FIELD(cad.g2_curvature)},
      {"--samples", G::Continuity, "Continuity: points measured along each edge", CS_FIELD(cad.samples)},
      {"--aa", G::Render,
       "Anti-aliasing of the patterns: on (coarser levels where stripes crowd) | off (the unfiltered formulas)",
       CS_FIELD(aa), F::OnOff},
      {"--aa-spacing", G::Render, "With --aa on: the closest the maxima may come on screen, pixels (1 .. 1000)",
       CS_FIELD(aa_spacing)},
      {"--eval", G::Render, "Mapping functions: direct (summed) or lut (tables)", CS_FIELD(eval)},
      {"--study-type", G::Study, "Study scene: imperfection line | triangle", CS_FIELD(study_type)},
      {"--study-at", G::Study, "Study scene: patch centre LAT,LON in degrees", CS_FIELD(study_at), F::Pair},
      {"--study-orient", G::Study, "Study scene: patch rotation, degrees", CS_FIELD(study_orient)},
      {"--study-tilt", G::Study, "Study scene: normal tilt in the patch, degrees", CS_FIELD(study_tilt)},
      {"--seed", G::Study, "Study scene and random seeds: draw the patch's place and orientation, and --random's "
                           "seeds, from this seed",
       CS_FIELD(seed)},
      {"--preset", G::Shading, "Parameter set: a built-in name (" + presets + ") or a FILE.json (see docs/cli.md)",
       CS_FIELD(shading.preset)},
      {"--mode", G::Shading,
       "phong | coolwarm (plain illumination) | cycle | hatched | zebra (classic reflection lines) | isophotes "
       "(constant N.L) | highlight-lines (linear lights far away; the patterns over the preset's base illumination) "
       "| curvature | draft (maps of the surface: --curvature, --pull)",
       CS_FIELD(shading.mode)},
      {"--base", G::Shading, "Illumination under the pattern: none | phong | coolwarm", CS_FIELD(shading.base)},
      {"--highlights", G::Shading, "Phong specular highlights on top: on | off", CS_FIELD(shading.highlights), F::OnOff},
      {"--spacing", G::Shading, "Spacing of the cycle maxima, degrees (0.01 .. 180)", CS_FIELD(shading.spacing)},
      {"--width", G::Shading, "Width of the cycle prototype, degrees (0.01 .. 180)", CS_FIELD(shading.width)},
      {"--profile", G::Shading, "Cycle prototype: gauss | hat | box | ramp", CS_FIELD(shading.profile)},
      {"--hspacing", G::Shading, "Spacing of the hatching maxima, degrees", CS_FIELD(shading.hspacing)},
      {"--hwidth", G::Shading, "Width of the hatching prototype, degrees", CS_FIELD(shading.hwidth)},
      {"--hprofile", G::Shading, "Hatching prototype: gauss | hat | box | ramp", CS_FIELD(shading.hprofile)},
      {"--strength", G::Shading, "Weight kc of the cycle pattern (0 .. 10)", CS_FIELD(shading.strength)},
      {"--hstrength", G::Shading, "Weight kh of the hatching (0 .. 10)", CS_FIELD(shading.hstrength)},
      {"--combine", G::Shading, "How hatching joins the cycles: modulate | add", CS_FIELD(shading.combine)},
      {"--tubes", G::Shading, "Zebra and highlight-line tubes: horizontal | vertical", CS_FIELD(shading.tubes)},
      {"--arccos", G::Shading, "on: alpha = arccos(R.V), equidistant stripes (default); off: (1 - R.V) pi/2",
       CS_FIELD(shading.arccos), F::OnOff},
      {"--silhouettes", G::Shading, "Draw silhouette lines", CS_FIELD(shading.silhouettes)},
      {"--save-preset", G::Shading, "Also write the effective parameters as JSON", CS_FIELD(shading.save_preset)},
      {"--curvature", G::Analysis,
       "With --mode curvature: " + join(core::curvature_quantity_names()) +
           " (curvatures in 1/model units, positive where the surface bends away from its outside; radius in "
           "model units)",
       CS_FIELD(analysis.curvature)},
      {"--pull", G::Analysis, "Draft: the pull direction x,y,z (default the view's up)", CS_FIELD(analysis.pull),
       F::Vec3},
      {"--draft-angle", G::Analysis,
       "Draft: the draft a face needs, degrees; faces at or above it are positive, at or below minus it negative",
       CS_FIELD(analysis.draft_angle)},
      {"--range", G::Analysis, "Curvature map: the values at the two ends of the colours LO,HI (default automatic)",
       CS_FIELD(analysis.range), F::Pair},
      {"--percentiles", G::Analysis,
       "Curvature map: the automatic range's percentiles of the image's values LO,HI (symmetric about 0 for "
       "signed quantities)",
       CS_FIELD(analysis.percentiles), F::Pair},
      {"--legend", G::Analysis,
       "Draw keys into the image: a curvature map's colour bar (values, units), the draft classes, the colour "
       "bar of field lines coloured by --colour-by, the continuity classes of --edges continuity",
       CS_FIELD(analysis.legend)},
      {"--aov", G::Output, "Float channels to write, comma-separated: " + join(render::aov_names()),
       CS_FIELD(aov_list)},
  };
}

#undef CS_FIELD

template <class T>
T parse_number(const std::string& flag, const std::string& text) {
  T v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw std::invalid_argument(flag + ": expected a number, got '" + text + "'");
  return v;
}

}  // namespace

const std::vector<Group>& all_groups() {
  using G = Group;
  static const std::vector<G> groups{G::Scene, G::Files, G::Camera,     G::Render, G::Output, G::Shading, G::Analysis,
                                     G::Cad,   G::Continuity, G::Curves, G::Flow,   G::Volume,  G::Study};
  return groups;
}

const std::vector<Group>& input_groups() {
  static const std::vector<Group> groups = [] {
    std::vector<Group> g = all_groups();
    std::erase(g, Group::Output);
    return g;
  }();
  return groups;
}

const std::vector<Option>& options() {
  static const std::vector<Option> table = make_table();
  return table;
}

std::string keyword(const Option& option) {
  std::string k = option.flag.starts_with("--") ? option.flag.substr(2) : option.flag;
  for (char& c : k) c = c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return k;
}

const Option* find_option(const std::string& name) {
  for (const Option& o : options())
    if (o.flag == name || keyword(o) == name) return &o;
  return nullptr;
}

std::optional<std::string> value_text(const Option& option, const SceneRequest& request) {
  // The table's accessors take a mutable request; reading through them changes nothing.
  Field f = option.field(const_cast<SceneRequest&>(request));
  return std::visit(
      [](auto* p) -> std::optional<std::string> {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) return *p;
        else if constexpr (std::is_same_v<T, bool>) return *p ? std::optional<std::string>("") : std::nullopt;
        else if constexpr (std::is_same_v<T, double>) return exact_number(*p);
        else if constexpr (std::is_same_v<T, std::optional<double>>)
          return *p ? std::optional<std::string>(exact_number(**p)) : std::nullopt;
        else return std::to_string(*p);
      },
      f);
}

void set_from_text(const Option& option, SceneRequest& request, const std::string& text) {
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) *p = text;
        else if constexpr (std::is_same_v<T, bool>) {
          if (text != "" && text != "on" && text != "true" && text != "off" && text != "false")
            throw std::invalid_argument(option.flag + ": a flag takes no value, or on or off, not '" + text + "'");
          *p = text == "" || text == "on" || text == "true";
        }
        else if constexpr (std::is_same_v<T, std::optional<double>>) *p = parse_number<double>(option.flag, text);
        else *p = parse_number<T>(option.flag, text);
      },
      option.field(request));
}

std::vector<std::string> to_arguments(const SceneRequest& request, const std::vector<Group>& groups) {
  const SceneRequest defaults;
  std::vector<std::string> out;
  for (const Option& o : options()) {
    if (!groups.empty() && std::find(groups.begin(), groups.end(), o.group) == groups.end()) continue;
    const auto value = value_text(o, request);
    if (!value || value == value_text(o, defaults)) continue;
    // NaN is not equal to itself: a NaN given stays given.
    if (o.flag == "MODEL") {
      out.insert(out.begin(), *value);
      continue;
    }
    out.push_back(o.flag);
    if (!std::holds_alternative<bool*>(o.field(const_cast<SceneRequest&>(request)))) out.push_back(*value);
  }
  return out;
}

}  // namespace cs::scene
