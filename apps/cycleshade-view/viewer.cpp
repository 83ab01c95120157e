#include "viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include <glm/geometric.hpp>

#include <cs/core/colour_map.h>
#include <cs/core/mapping_function.h>
#include <cs/core/presets.h>
#include <cs/geom/camera.h>
#include <cs/geom/view_fit.h>
#include <cs/io/camera_json.h>
#include <cs/io/image_writers.h>
#include <cs/io/preset_json.h>
#include <cs/render/line_overlay.h>
#include <cs/report/legend.h>
#include "gl/frame_texture.h"
#include "gl/gl_renderer.h"
#include "gl/glfw_context.h"

#include <cs/scene/annotations.h>
#include <cs/scene/option_table.h>
#include <cs/scene/values.h>

#include "terminal_reporter.h"
#include "file_browser.h"
#include "cs/view/analysis_readout.h"
#include "cs/view/drag_gesture.h"
#include "cs/view/orbit_camera.h"
#include "cs/view/render_command_line.h"
#include "cs/view/scene_loader.h"
#include "cs/view/view_layout.h"

namespace cs::view {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPanelWidth = 340;  // the panels' column at the window's left (view_layout.h)

// The scene, what the panels edit, and the image last drawn.
// The orbit of the first view. A --view is taken about the model's up axis (the top view's
// camera has the model's back as its up, which would make that the orbit's axis).
OrbitCamera orbit_of(const geom::Camera& first, const scene::SceneRequest& request, const geom::Scene& scene) {
  OrbitCamera o = OrbitCamera::from(first);
  if (const auto view = geom::standard_view_from_string(request.view)) {
    o.up = request.up.empty() ? glm::normalize(scene.camera.up) : glm::normalize(scene::parse_vec3("--up", request.up));
    o.look_from(*view);
  }
  return o;
}

struct Viewer {
  const ViewerOptions& options;
  scene::SceneRequest view;  // as given, MODEL replaced by what was opened since
  geom::Scene scene;
  render::LineStyle lines;  // how its CAD edges are drawn (from its bounds: once per load)
  render::RenderSettings settings;
  scene::ShadingRequest shading;  // the overrides (spacing, mode, ...) on top of `preset`
  core::ShadingParams preset;   // the preset, as edited in "Colours and light"
  bool preset_edited = false;   // then the render command takes it from a file
  OrbitCamera camera;
  std::optional<geom::Camera> lock;  // lock patterns: the camera they are shaded from
  render::gl::GlRenderer* renderer = nullptr;
  SceneLoader loader;
  FileBrowser browser;
  enum class Browse { Model, Preset, Camera } browsing = Browse::Model;
  bool dirty = true, moving = false, show_help = false;
  std::optional<render::RenderSettings> pending_look;  // a frame drawn in the last look meanwhile (render_to_texture)
  bool panels_shown = true;  // Tab hides them: the view takes the whole window
  ViewRect area;             // where the view is drawn this frame (right of the panels)
  DragGesture drag;          // the drag under way: by the distance from where it began
  double drag_x = 0, drag_y = 0;  // the cursor the view was last drawn for
  bool frame_first = true;   // a model's first view is framed into the view's area (once it is known)
  bool high_res = false;  // R: the view at `scale` times the window's size
  bool quit = false;      // Esc (with no dialog open: then Esc closes that)
  int scale = 4;
  char preset_path[1024] = "preset.json", camera_path[1024] = "camera.json";
  std::string error;     // the last problem, shown in the panel
  std::string message;   // the last screenshot or command
  double frame_ms = 0;
  int shots = 0;
  render::gl::FrameTexture texture;
  char open_path[1024] = "";
  bool focus_open = false;
  bool window_shot = false;  // shift+S: the whole window, panels included, after drawing
  bool shot = false, command = false;  // S, C
  bool enter = false;  // Enter pressed this frame (a field's press may fall within one slow frame)
  // Keys pressed since the last frame (key, mods), from GLFW's callback: a press and its
  // release within one slow frame would be lost to a per-frame look at the keys.
  std::vector<std::pair<int, int>> keys;
  std::string pending_open;  // a file dropped on the window
  render::Frame probe;  // a curvature or draft map's channels of the last frame (the readout)
  char pull_text[64] = "";  // the draft's pull direction as typed (empty: the view's up)
  char rake_text[256] = "", range_text[64] = "";  // field lines' seeds and colour range as typed

  explicit Viewer(const ViewerOptions& o) : options(o), view(o.view), shading(o.view.shading) {
    app::TerminalReporter reporter("cycleshade-view", false);
    scene = scene::load_scene(view, reporter);
    lines = scene::line_style(scene);
    settings = scene::render_settings(view, scene);
    settings.spp = view.spp;  // --quality final is for pictures (the copied command carries it), not every frame
    camera = orbit_of(settings.camera, view, scene);
    lock = settings.pattern_camera;
    preset = shading.preset_params();
    std::snprintf(rake_text, sizeof rake_text, "%s", view.flow.rake.c_str());
    std::snprintf(range_text, sizeof range_text, "%s", view.curves.colour_range.c_str());
  }

  // The parameters shown: the (edited) preset with the overrides applied.
  [[nodiscard]] core::ShadingParams params() const { return shading.applied_to(preset); }
};

void show_error(Viewer& v, const std::string& e) {
  v.error = e;
  std::cerr << "cycleshade-view: error: " << e << std::endl;
}

// Starts loading `next` on the worker thread; the scene shown stays until it is done.
void start_loading(Viewer& v, scene::SceneRequest next) {
  if (!v.loader.start(std::move(next))) show_error(v, "still loading " + v.loader.file() + ": wait for it");
}

// Opens `file` in place of the current model (loaded on the worker thread).
void open_model(Viewer& v, const std::string& file) {
  scene::SceneRequest next = v.view;
  next.model = file;
  next.scene.clear();
  start_loading(v, std::move(next));
}

// A finished load replaces the scene (and the camera, for another model); a failed one
// keeps the scene and says why.
void finish_loading(Viewer& v) {
  std::optional<SceneLoader::Result> r = v.loader.take();
  if (!r) return;
  for (const std::string& w : r->warnings) std::cerr << "cycleshade-view: " << w << std::endl;
  if (!r->scene) return show_error(v, r->error);
  const bool same_model = r->options.model == v.view.model && r->options.scene == v.view.scene;
  v.renderer->keep_uploaded(nullptr);  // the old scene's buffers go before it does
  v.scene = std::move(*r->scene);
  v.lines = scene::line_style(v.scene);
  v.renderer->keep_uploaded(&v.scene);
  if (!same_model) {
    v.settings.camera = r->settings->camera;
    v.camera = orbit_of(r->settings->camera, r->options, v.scene);
    v.lock.reset();
    v.frame_first = true;
  }
  const std::string opened = "opened " + (r->options.model.empty() ? r->options.scene : r->options.model);
  std::cout << opened << std::endl;
  v.message = r->warnings.empty() ? opened : r->warnings.back();  // the panel shows the last warning
  // The line width and halo apply at once, not through a load: edits made while it ran stay.
  const double width = v.view.curves.width, halo = v.view.curves.halo;
  v.view = std::move(r->options);
  v.view.curves.width = width, v.view.curves.halo = halo;
  v.view.curves.apply(v.settings);
  v.error.clear();
  v.dirty = true;
}

// F: the part framed into the view beside the panels by what is drawn, from where the view
// looks (geom::fitted_camera, as `render` frames a first view).
void frame_view(Viewer& v) {
  const double aspect = static_cast<double>(v.area.width) / v.area.height;
  v.camera = OrbitCamera::from(geom::fitted_camera(v.camera.camera(), v.scene, aspect));  // about the same up
  v.dirty = true;
}

// A model's first view, as render frames it (scene::fits_first_view; and not after --zoom):
// the part framed into the view beside the panels by what is drawn, from its direction.
void frame_first_view(Viewer& v) {
  if (!std::exchange(v.frame_first, false) || !scene::fits_first_view(v.view, v.scene) || v.view.zoom) return;
  frame_view(v);
}

// The view state as `render` takes it: camera, shading options, size.
ViewState state_of(const Viewer& v, int width, int height) {
  ViewState s;
  s.camera = v.camera.camera();
  s.lock = v.lock;
  s.shading = v.shading;
  s.light = v.settings.light.direction;
  s.world_light = v.settings.light.world_space;
  s.edges = v.view.edges;
  s.aa = v.settings.aa;
  s.legend = !report::scene_legends(v.scene, v.view.analysis.params(v.shading.mode), v.probe.analysis_range).empty();
  s.width = width, s.height = height;
  return s;
}

bool edge_labels_shown(const Viewer& v) { return v.view.edge_labels && !v.scene.labels.empty(); }

// What a frame of the view at width x height is rendered with (the window's size, or less
// while moving).
render::RenderSettings frame_settings(const Viewer& v, int width, int height) {
  render::RenderSettings s = v.settings;
  s.width = width, s.height = height;
  s.camera = v.camera.camera();
  s.pattern_camera = v.lock;
  s.shading = v.params();
  s.analysis = v.view.analysis.params(v.shading.mode);
  const bool map = s.analysis.kind != core::AnalysisKind::None;
  s.aovs = map ? readout_channels() : std::vector<render::Aov>{};
  if (edge_labels_shown(v)) s.aovs.push_back(render::Aov::Depth);  // labels behind the part are left out
  if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
  return s;
}

// Whether the frame stays on the GPU: nothing drawn over it on the CPU (the lines, edge
// labels and legends are) and no map, whose colours and readout need its channels.
bool drawn_on_the_gpu(const Viewer& v, const render::RenderSettings& s) {
  return render::gl::GlRenderer::renders_to_texture(s) && v.scene.lines.empty() && !edge_labels_shown(v) &&
         report::scene_legends(v.scene, s.analysis, std::nullopt).empty();
}

// Renders the scene at width x height, read back for what is drawn over it on the CPU.
render::Frame render_frame(render::Renderer& r, Viewer& v, int width, int height) {
  const render::RenderSettings s = frame_settings(v, width, height);
  const bool labels = edge_labels_shown(v);
  render::Frame f = render::render_with_lines(r, v.scene, s, v.lines);
  if (labels) {  // the edges' numbers as `render --edge-labels` draws them (the depth dropped again)
    scene::SceneRequest numbers = v.view;
    numbers.analysis.legend = false, numbers.aov_list.clear();
    (void)scene::annotate(f, numbers, v.scene, s);
  }
  // The keys of the map, the coloured field lines and the edges by continuity.
  (void)report::draw_legends(f.width, f.height, f.rgb, report::scene_legends(v.scene, s.analysis, f.analysis_range));
  return f;
}

// The frame a camera-relative light turns with: the locked camera's while the patterns are
// locked (render::pattern_frame), else the view's.
geom::CameraFrame light_frame(const Viewer& v) { return geom::camera_frame(v.lock ? *v.lock : v.camera.camera()); }

// The light's direction in that frame, whichever space it is kept in.
core::Vec3 light_in_camera_space(const Viewer& v) {
  const render::Light& l = v.settings.light;
  const core::Vec3 d = glm::normalize(l.direction);
  return l.world_space ? light_frame(v).to_camera(d) : d;
}

void set_light_from_camera_space(Viewer& v, const core::Vec3& d) {
  render::Light& l = v.settings.light;
  l.direction = l.world_space ? light_frame(v).to_world(d) : d;
}

// The light's space switched, its direction kept (it does not jump).
void set_world_light(Viewer& v, bool world) {
  const core::Vec3 d = light_in_camera_space(v);
  v.settings.light.world_space = world;
  set_light_from_camera_space(v, d);
  v.dirty = true;
}

// L: the patterns locked to the current camera, or free again.
void toggle_lock(Viewer& v) {
  if (v.lock) v.lock.reset();
  else v.lock = v.camera.camera();
  v.message = v.lock ? "patterns locked: they stay on the object while it turns" : "patterns follow the view";
  v.dirty = true;
}

// A drag that starts in the view orbits (left), pans (shift+left, middle) or moves the light
// (ctrl+left) by the distance from the press (drag_gesture.h): the same at any frame rate.
void handle_drag(Viewer& v) {
  const ImGuiIO& io = ImGui::GetIO();
  const int button = ImGui::IsMouseDown(2) ? 2 : 0;
  const bool down = ImGui::IsMouseDown(0) || ImGui::IsMouseDown(2);
  if (!v.drag.active() && down && !io.WantCaptureMouse) {
    // From where the button went down (a press and the first motion may share a frame).
    const ImVec2 press = io.MouseClickedPos[button];
    if (!v.area.contains(press.x, press.y)) return;
    using K = DragGesture::Kind;
    const K kind = button == 2 || io.KeyShift ? K::Pan : io.KeyCtrl ? K::Light : K::Orbit;
    v.drag.begin(kind, press.x, press.y, v.camera, light_in_camera_space(v));
    v.drag_x = press.x, v.drag_y = press.y;
  }
  if (!v.drag.active()) return;
  if (!down) {
    v.drag.end();
    v.moving = false;
    v.dirty = true;  // full quality once still
    return;
  }
  v.moving = true;
  if (io.MousePos.x == v.drag_x && io.MousePos.y == v.drag_y) return;
  v.drag_x = io.MousePos.x, v.drag_y = io.MousePos.y;
  if (v.drag.kind() == DragGesture::Kind::Light) set_light_from_camera_space(v, v.drag.light_at(v.drag_x, v.drag_y, v.area.height));
  else v.camera = v.drag.camera_at(v.drag_x, v.drag_y, v.area.height);
  v.dirty = true;
}

// A drag under way starts again from the camera as it is now (a key or the wheel changed
// it), at the cursor: else its next motion would put back the camera it started from.
void restart_drag(Viewer& v) {
  if (v.drag.active()) v.drag.begin(v.drag.kind(), v.drag_x, v.drag_y, v.camera, light_in_camera_space(v));
}

// Mouse and keys the panels do not take: drags, zoom; ctrl+wheel steers the spacing.
void handle_input(Viewer& v) {
  const ImGuiIO& io = ImGui::GetIO();
  handle_drag(v);
  if (!io.WantCaptureMouse && io.MouseWheel != 0 && v.area.contains(io.MousePos.x, io.MousePos.y)) {
    if (io.KeyCtrl) {
      const double spacing = v.params().cycle.g.spacing * 180 / kPi;
      v.shading.spacing = std::clamp(spacing * std::pow(1.1, io.MouseWheel), 0.5, 180.0);
    } else {
      v.camera.zoom(io.MouseWheel);
      restart_drag(v);
    }
    v.dirty = true;
  }
  const std::vector<std::pair<int, int>> keys = std::exchange(v.keys, {});
  v.enter = false;
  for (const auto& k : keys) {
    v.enter = v.enter || k.first == GLFW_KEY_ENTER || k.first == GLFW_KEY_KP_ENTER;
    if (k.first != GLFW_KEY_ESCAPE) continue;
    if (v.browser.is_open()) v.browser.close();
    else v.quit = true;
  }
  if (io.WantTextInput) return;  // typed into a field (a dialog open leaves the keys to the view)
  for (const auto& [key, mods] : keys) {
    switch (key) {
      case GLFW_KEY_F: frame_view(v); break;
      case GLFW_KEY_TAB: v.panels_shown = !v.panels_shown, v.dirty = true; break;
      case GLFW_KEY_1: v.camera.look_from(StandardView::Front), v.dirty = true; break;
      case GLFW_KEY_2: v.camera.look_from(StandardView::Top), v.dirty = true; break;
      case GLFW_KEY_3: v.camera.look_from(StandardView::Side), v.dirty = true; break;
      case GLFW_KEY_4: v.camera.look_from(StandardView::Iso), v.dirty = true; break;
      case GLFW_KEY_P: v.camera.orthographic = !v.camera.orthographic, v.dirty = true; break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1: v.show_help = !v.show_help; break;
      case GLFW_KEY_S: ((mods & GLFW_MOD_SHIFT) ? v.window_shot : v.shot) = true; break;
      case GLFW_KEY_C: v.command = true; break;
      case GLFW_KEY_O: v.focus_open = true, v.panels_shown = true; break;
      case GLFW_KEY_L: toggle_lock(v); break;
      case GLFW_KEY_R: v.high_res = true; break;
      default: break;
    }
    restart_drag(v);  // a drag under way goes on from the camera the key made
  }
}

// The next output file's name in the screenshot directory (each written one counts).
std::filesystem::path output_file(const Viewer& v, const std::string& stem, const std::string& extension) {
  return std::filesystem::path(v.options.screenshot_dir) / (stem + "-" + std::to_string(v.shots + 1) + extension);
}

void screenshot(render::Renderer& r, Viewer& v, int width, int height) {
  const std::filesystem::path file = output_file(v, "cycleshade-view", ".png");
  const render::Frame f = render_frame(r, v, width, height);
  io::write_png(file, f.width, f.height, f.rgb);
  ++v.shots;
  v.message = file.string();
  std::cout << "screenshot " << file.string() << std::endl;
}

void copy_command(GLFWwindow* window, Viewer& v, int width, int height) {
  ViewState state = state_of(v, width, height);
  if (v.preset_edited) {  // the edited colours and weights travel as a preset file
    const std::filesystem::path preset = output_file(v, "cycleshade-render", ".json");
    io::write_preset_file(preset, v.preset);
    state.shading.preset = preset.string();
  }
  const std::string line = render_command_line(v.view, state, output_file(v, "cycleshade-render", ".png").string());
  glfwSetClipboardString(window, line.c_str());
  v.message = "copied: " + line;
  std::cout << "command " << line << std::endl;
}

// R: the view at `scale` times the window's size, rendered offscreen in the same context.
void high_res_render(render::Renderer& r, Viewer& v, int width, int height) {
  const std::filesystem::path file = output_file(v, "cycleshade-view-" + std::to_string(v.scale) + "x", ".png");
  const render::Frame f = render_frame(r, v, width * v.scale, height * v.scale);
  io::write_png(file, f.width, f.height, f.rgb);
  ++v.shots;
  v.message = file.string() + " (" + std::to_string(f.width) + "x" + std::to_string(f.height) + ")";
  std::cout << "render " << file.string() << std::endl;
}

void save_camera(Viewer& v) {
  io::write_camera_file(v.camera_path, v.camera.camera());
  v.message = "camera saved to " + std::string(v.camera_path);
  std::cout << "camera " << v.camera_path << std::endl;
}

void load_camera(Viewer& v, const std::string& file) {
  const geom::Camera c = io::read_camera_file(file);
  v.camera = OrbitCamera::from(c);
  v.message = "camera from " + file;
  v.dirty = true;
}

// The parameters shown, overrides and edits included, become the preset FILE.
void save_preset(Viewer& v) {
  const core::ShadingParams p = v.params();
  io::write_preset_file(v.preset_path, p);
  v.shading = scene::ShadingRequest{};
  v.shading.preset = v.preset_path;
  v.shading.silhouettes = p.silhouette.enabled;
  v.preset = p;
  v.preset_edited = false;
  v.message = "preset saved to " + std::string(v.preset_path);
  std::cout << "preset " << v.preset_path << std::endl;
}

// A preset (a name or a FILE.json) in place of the current one, the overrides dropped.
void load_preset(Viewer& v, const std::string& preset) {
  scene::ShadingRequest next;
  next.preset = preset;
  v.preset = next.preset_params();  // throws before anything changes
  v.shading = next;
  v.preset_edited = false;
  v.dirty = true;
}

// The window as drawn, panels included (rows bottom-up in GL, top-down in the PNG).
void save_window(Viewer& v, int width, int height) {
  const std::filesystem::path file = output_file(v, "cycleshade-view-window", ".png");
  io::write_png(file, width, height, render::gl::read_window(width, height));
  ++v.shots;
  v.message = file.string();
  std::cout << "window " << file.string() << std::endl;
}

// The g_c plot over alpha in [0, 180] degrees, beside the controls.
void plot_mapping(const core::ShadingParams& p) {
  float values[181];
  for (int i = 0; i <= 180; ++i) values[i] = static_cast<float>(core::evaluate(p.cycle.g, i * kPi / 180).sum);
  ImGui::PlotLines("g_c", values, 181, 0, "g_c over alpha, 0..180 deg", 0.0f, 1.2f, ImVec2(0, 60));
  if (p.pattern == core::Pattern::Hatched) {
    for (int i = 0; i <= 180; ++i) values[i] = static_cast<float>(core::evaluate(p.hatch.g, i * kPi / 180).sum);
    ImGui::PlotLines("g_h", values, 181, 0, "g_h over alpha", 0.0f, 1.2f, ImVec2(0, 60));
  }
}

// An editable angle: the option if set, else the preset's value.
bool angle_slider(const char* label, std::optional<double>& option, double preset_radians, float lo, float hi) {
  float degrees = static_cast<float>(option ? *option : preset_radians * 180 / kPi);
  if (!ImGui::SliderFloat(label, &degrees, lo, hi, "%.2f deg", ImGuiSliderFlags_Logarithmic)) return false;
  option = degrees;
  return true;
}

bool combo(const char* label, std::string& value, const std::vector<std::string>& items, const char* unset) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.empty() ? unset : value.c_str())) {
    for (const std::string& item : items)
      if (ImGui::Selectable(item.c_str(), item == value)) value = item, changed = true;
    ImGui::EndCombo();
  }
  return changed;
}

// Runs `action`, showing what it throws as the error (the viewer goes on).
template <class Action>
void guarded(Viewer& v, Action action) {
  try {
    action();
  } catch (const std::exception& e) {
    show_error(v, e.what());
  }
}

bool colour_edit(const char* label, core::Rgb& c) {
  float rgb[3] = {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)};
  if (!ImGui::ColorEdit3(label, rgb, ImGuiColorEditFlags_Float)) return false;
  c = core::Rgb{rgb[0], rgb[1], rgb[2]};
  return true;
}

// The light's direction as a point on the disc of the hemisphere facing the viewer (camera
// space; hollow when behind): drag it there, or ctrl+drag in the view.
bool light_disc(Viewer& v) {
  core::Vec3 d = light_in_camera_space(v);
  const float radius = 36;
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  const ImVec2 centre(corner.x + radius, corner.y + radius);
  ImGui::InvisibleButton("light", ImVec2(2 * radius, 2 * radius));
  bool changed = false;
  if (ImGui::IsItemActive()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    double x = (m.x - centre.x) / radius, y = (centre.y - m.y) / radius;
    const double r = std::hypot(x, y);
    if (r > 0.999) x *= 0.999 / r, y *= 0.999 / r;
    const double z = std::sqrt(std::max(0.0, 1 - x * x - y * y)) * (d.z < 0 ? -1 : 1);
    d = {x, y, z};
    set_light_from_camera_space(v, d);
    changed = true;
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddCircle(centre, radius, IM_COL32(160, 160, 160, 255), 48);
  const ImVec2 dot(centre.x + static_cast<float>(d.x) * radius, centre.y - static_cast<float>(d.y) * radius);
  if (d.z >= 0) draw->AddCircleFilled(dot, 5, IM_COL32(255, 220, 120, 255));
  else draw->AddCircle(dot, 5, IM_COL32(255, 220, 120, 255));
  return changed;
}

// A curvature or draft map's controls, and the values under the cursor.
bool analysis_panel(Viewer& v) {
  if (!scene::is_analysis_mode(v.shading.mode)) return false;
  scene::AnalysisRequest& a = v.view.analysis;
  bool changed = false;
  if (v.shading.mode == "curvature") {
    changed |= combo("quantity", a.curvature, core::curvature_quantity_names(), "mean");
    bool fixed = !a.range.empty();
    if (ImGui::Checkbox("fixed range", &fixed)) {
      const auto shown = v.probe.analysis_range.value_or(std::pair{-1.0, 1.0});
      a.range = fixed ? scene::format_number(shown.first) + "," + scene::format_number(shown.second) : "";
      changed = true;
    }
    if (fixed) {
      auto [lo, hi] = scene::parse_pair("--range", a.range);
      float r[2] = {static_cast<float>(lo), static_cast<float>(hi)};
      if (ImGui::InputFloat2("range", r, "%.4g") && r[0] < r[1]) {
        a.range = scene::format_number(r[0]) + "," + scene::format_number(r[1]);
        changed = true;
      }
    } else if (v.probe.analysis_range) {
      ImGui::TextDisabled("range %.4g .. %.4g (percentiles %s)", v.probe.analysis_range->first,
                          v.probe.analysis_range->second, a.percentiles.c_str());
    }
    if (v.scene.exact_normals)
      ImGui::TextDisabled("CAD part: the B-rep's curvature at the vertices,\n"
                          "interpolated; render --backend cpu: at every pixel");
  } else {
    float angle = static_cast<float>(a.draft_angle);
    if (ImGui::SliderFloat("draft angle", &angle, 0.1f, 45.0f, "%.1f deg")) a.draft_angle = angle, changed = true;
    if (ImGui::InputText("pull x,y,z", v.pull_text, sizeof v.pull_text, ImGuiInputTextFlags_EnterReturnsTrue)) {
      a.pull = v.pull_text;
      changed = true;
    }
    if (a.pull.empty()) ImGui::TextDisabled("pull: the view's up");
  }
  const ImGuiIO& io = ImGui::GetIO();
  int x = 0, y = 0;
  if (!io.WantCaptureMouse && frame_pixel(v.area, v.probe.width, v.probe.height, io.MousePos.x, io.MousePos.y, x, y))
    if (auto text = readout(v.probe, x, y)) ImGui::TextUnformatted(text->c_str());
  return changed;
}

// Field lines, as `render`'s curve options: width and halo at once; colours, seeds and
// tracing with the lines traced again on the worker thread (the view stays meanwhile).
bool field_lines_panel(Viewer& v) {
  scene::CurveRequest& c = v.view.curves;
  bool changed = false;
  float width = static_cast<float>(c.width), halo = static_cast<float>(c.halo);
  if (ImGui::SliderFloat("line width", &width, 0.5f, 12.0f, "%.1f px")) c.width = width, changed = true;
  if (ImGui::SliderFloat("halo", &halo, 0.0f, 8.0f, "%.1f px")) c.halo = halo, changed = true;
  if (changed) c.apply(v.settings);
  scene::SceneRequest next = v.view;
  bool retrace = combo("colour by", next.curves.colour_by, {"none", "speed", "time"}, "none");
  if (next.curves.colour_by != "none") {
    retrace |= combo("colour map", next.curves.colour_map, core::ColourMap::names(), "viridis");
    if (ImGui::InputText("range lo,hi", v.range_text, sizeof v.range_text, ImGuiInputTextFlags_EnterReturnsTrue))
      next.curves.colour_range = v.range_text, retrace = true;
    if (next.curves.colour_range.empty()) ImGui::TextDisabled("range: 2nd to 98th percentile");
  }
  retrace |= combo("direction", next.flow.direction, {"forward", "backward", "both"}, "both");
  if (ImGui::InputText("rake", v.rake_text, sizeof v.rake_text, ImGuiInputTextFlags_EnterReturnsTrue))
    next.flow.rake = v.rake_text, next.flow.random = -1, retrace = true;
  ImGui::TextDisabled("rake: x,y,z:x,y,z:N, then Enter");
  int random = std::max(next.flow.random, 0);
  if (next.flow.rake.empty() && next.flow.plane.empty() && next.flow.seeds_file.empty() && next.flow.even <= 0 &&
      ImGui::InputInt("random seeds (0: 100)", &random, 0, 0, ImGuiInputTextFlags_EnterReturnsTrue))
    next.flow.random = random > 0 ? std::min(random, 100000) : -1, retrace = true;
  float length = static_cast<float>(next.flow.max_length);
  if (ImGui::InputFloat("max length", &length, 0, 0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue))
    next.flow.max_length = std::max(length, 0.0f), retrace = true;
  if (next.flow.max_length <= 0) ImGui::TextDisabled("max length 0: 4 diagonals of the domain");
  // (A combo picked again, a value typed as it was: nothing to trace again.)
  if (retrace && scene::to_arguments(next) != scene::to_arguments(v.view)) start_loading(v, std::move(next));
  return changed;
}

// Lambert weight, strengths, base and colours of the preset (then taken as edited), the light.
bool appearance_panel(Viewer& v) {
  bool changed = false, edited = false;
  core::ShadingParams& p = v.preset;
  float lambert = static_cast<float>(p.cycle.lambert_weight);
  if (ImGui::SliderFloat("Lambert weight", &lambert, 0, 1)) p.cycle.lambert_weight = lambert, edited = true;
  float kc = static_cast<float>(v.shading.strength.value_or(p.cycle.strength));
  if (ImGui::SliderFloat("cycle strength", &kc, 0, 1)) v.shading.strength = kc, changed = true;
  if (p.pattern == core::Pattern::Hatched || v.shading.mode == "hatched") {
    float kh = static_cast<float>(v.shading.hstrength.value_or(p.hatch.strength));
    if (ImGui::SliderFloat("hatch strength", &kh, 0, 1)) v.shading.hstrength = kh, changed = true;
  }
  std::string base = core::to_string(p.base);
  if (combo("base", base, {"none", "phong", "coolwarm"}, "phong")) p.base = *core::base_from_string(base), edited = true;
  edited |= colour_edit("surface (Phong)", p.phong.colour);
  edited |= colour_edit("cool", p.cool_warm.cool);
  edited |= colour_edit("warm", p.cool_warm.warm);
  edited |= colour_edit("object (cool/warm)", p.cool_warm.object);
  ImGui::Text("light");
  changed |= light_disc(v);
  ImGui::SameLine();
  ImGui::BeginGroup();
  bool world = v.settings.light.world_space;
  if (ImGui::Checkbox("fixed in the world", &world)) set_world_light(v, world);
  ImGui::TextDisabled("ctrl+drag in the view\nmoves it too");
  ImGui::EndGroup();
  if (edited) v.preset_edited = true;
  return changed || edited;
}

// One file row: the path typed, Save, Load, "..." for the dialog.
template <class Save, class Load>
void file_row(Viewer& v, const char* what, char* path, std::size_t size, Viewer::Browse browse, Save save, Load load) {
  ImGui::PushID(what);
  ImGui::SetNextItemWidth(-150);
  ImGui::InputText("##path", path, size);
  ImGui::SameLine();
  if (ImGui::Button("Save")) guarded(v, save);
  ImGui::SameLine();
  if (ImGui::Button("Load")) guarded(v, load);
  ImGui::SameLine();
  if (ImGui::Button("...")) v.browsing = browse, v.browser.open(std::string("Load ") + what, {}, false);
  ImGui::SameLine();
  ImGui::TextDisabled("%s", what);
  ImGui::PopID();
}

// Presets and cameras from and to JSON files (typed, or chosen in the file dialog).
void files_panel(Viewer& v) {
  file_row(v, "preset", v.preset_path, sizeof v.preset_path, Viewer::Browse::Preset, [&] { save_preset(v); },
           [&] { load_preset(v, v.preset_path); });
  file_row(v, "camera", v.camera_path, sizeof v.camera_path, Viewer::Browse::Camera, [&] { save_camera(v); },
           [&] { load_camera(v, v.camera_path); });
}

// The keys' and buttons' actions on the view (S, C, R), with the panels shown or not; the
// images are of the view's area, as the window shows it.
void actions(GLFWwindow* window, render::Renderer& r, Viewer& v) {
  const int width = v.area.width, height = v.area.height;
  if (std::exchange(v.shot, false)) guarded(v, [&] { screenshot(r, v, width, height); });
  if (std::exchange(v.command, false)) guarded(v, [&] { copy_command(window, v, width, height); });
  if (std::exchange(v.high_res, false)) guarded(v, [&] { high_res_render(r, v, width, height); });
}

// The panels, docked in a column at the window's left (scrolling where they are longer).
void panels(Viewer& v, int window_height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(v.area.x), static_cast<float>(window_height)), ImGuiCond_Always);
  ImGui::Begin("Shading", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  core::ShadingParams p;
  try {
    p = v.params();
  } catch (const std::exception& e) {
    v.error = e.what();
    p = *core::preset("default");
  }
  bool changed = false;
  // The spacing first: the one parameter the user must steer (ctrl+wheel over the view).
  ImGui::SetNextItemWidth(-70);
  changed |= angle_slider("spacing", v.shading.spacing, p.cycle.g.spacing, 1.0f, 90.0f);
  for (const std::string& w : core::shading_warnings(p)) {  // stripes that fill the surface: say why it went flat
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", w.c_str());
    ImGui::PopStyleColor();
  }
  std::string preset = v.shading.preset_is_file() ? std::string() : v.shading.preset;
  if (combo("preset", preset, core::preset_names(), v.shading.preset.c_str())) {
    // Another built-in preset under the same overrides (spacing, width, ...), as --preset does.
    v.shading.preset = preset;
    v.preset = v.shading.preset_params();
    v.preset_edited = false;
    changed = true;
  }
  changed |= combo("mode", v.shading.mode,
                   {"phong", "coolwarm", "cycle", "hatched", "zebra", "isophotes", "highlight-lines", "curvature", "draft"},
                   "(preset's)");
  changed |= analysis_panel(v);
  changed |= angle_slider("width", v.shading.width, p.cycle.g.profile.width, 0.1f, 90.0f);
  changed |= combo("profile", v.shading.profile, {"gauss", "hat", "box", "ramp"}, "(preset's)");
  if (p.pattern == core::Pattern::Zebra || p.pattern == core::Pattern::HighlightLines) {
    bool vertical = p.zebra.vertical;
    if (ImGui::Checkbox("vertical tubes", &vertical)) v.shading.tubes = vertical ? "vertical" : "horizontal", changed = true;
  }
  if (p.pattern == core::Pattern::Hatched) {
    changed |= angle_slider("hatch spacing", v.shading.hspacing, p.hatch.g.spacing, 1.0f, 90.0f);
    changed |= angle_slider("hatch width", v.shading.hwidth, p.hatch.g.profile.width, 0.1f, 90.0f);
  }
  changed |= ImGui::Checkbox("anti-aliasing", &v.settings.aa);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("silhouettes", &v.shading.silhouettes);
  bool locked = v.lock.has_value();
  if (ImGui::Checkbox("lock patterns (L)", &locked)) toggle_lock(v);
  if (v.scene.exact_normals) {  // a CAD part: its edges by continuity class, loaded with them
    ImGui::SameLine();
    bool edges = v.view.edges == "continuity";
    if (ImGui::Checkbox("edges by continuity", &edges)) {
      scene::SceneRequest next = v.view;
      next.edges = edges ? "continuity" : "none";
      next.edge_labels = next.edge_labels && edges;
      start_loading(v, std::move(next));
    }
    bool numbers = v.view.edge_labels;
    if (edges && ImGui::Checkbox("edge numbers", &numbers)) {  // as `continuity` lists them
      scene::SceneRequest next = v.view;
      next.edge_labels = numbers;
      start_loading(v, std::move(next));
    }
  }
  plot_mapping(p);
  if ((!v.view.field.empty() || !v.scene.curves.empty()) && ImGui::CollapsingHeader("Field lines"))
    changed |= field_lines_panel(v);
  if (ImGui::CollapsingHeader("Colours and light")) changed |= appearance_panel(v);
  if (ImGui::CollapsingHeader("Presets and cameras")) files_panel(v);
  if (ImGui::Button("Screenshot (S)")) v.shot = true;
  ImGui::SameLine();
  if (ImGui::Button("Copy render command (C)")) v.command = true;
  if (ImGui::Button("Render (R)")) v.high_res = true;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  ImGui::SliderInt("x the window", &v.scale, 1, 8);
  ImGui::SetNextItemWidth(-120);
  if (std::exchange(v.focus_open, false)) ImGui::SetKeyboardFocusHere();
  bool submitted = ImGui::InputText("##open", v.open_path, sizeof v.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
  // ImGui looks at the keys once a frame; the queue has every Enter, even one pressed and
  // released between two slow frames.
  submitted = submitted || (ImGui::IsItemActive() && v.enter);
  if (submitted) {
    open_model(v, v.open_path);
    ImGui::ClearActiveID();  // the keys are the view's again (S, C, ...), not the field's
  }
  ImGui::SameLine();
  if (ImGui::Button("Open")) open_model(v, v.open_path);
  ImGui::SameLine();
  if (ImGui::Button("Browse")) v.browsing = Viewer::Browse::Model, v.browser.open("Open model", {}, true);
  if (v.loader.busy()) {
    const double f = v.loader.progress();
    char text[64];
    std::snprintf(text, sizeof text, "%.1f s", v.loader.seconds());
    ImGui::ProgressBar(f >= 0 ? static_cast<float>(f) : 0.0f, ImVec2(-1, 0), text);
    ImGui::TextDisabled("loading %s%s", v.loader.file().c_str(), f >= 0 ? "" : " (no progress known)");
  }
  ImGui::Text("%s  %dx%d  %.0f ms a frame", v.moving ? "moving: half resolution" : "still", v.area.width,
              v.area.height, v.frame_ms);
  if (!v.message.empty()) ImGui::TextWrapped("%s", v.message.c_str());
  if (!v.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", v.error.c_str());
  ImGui::TextDisabled("H: help, Tab: hide the panels");
  ImGui::End();
  if (changed) v.dirty = true, v.error.clear();
}

// The file dialog and the help, over the view (with the panels shown or not).
void dialogs(Viewer& v, int window_width) {
  if (auto file = v.browser.draw()) {
    switch (v.browsing) {
      case Viewer::Browse::Model: open_model(v, *file); break;
      case Viewer::Browse::Preset: guarded(v, [&] { load_preset(v, *file); }); break;
      case Viewer::Browse::Camera: guarded(v, [&] { load_camera(v, *file); }); break;
    }
  }
  if (v.show_help) {
    // Its top-right corner at the window's (pivot 1, 0): the auto-sized box never runs off the right edge.
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(window_width) - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
    ImGui::Begin("Help", &v.show_help, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("left drag          orbit\nshift+left, middle pan\nctrl+left drag     move the light\n"
                "wheel              zoom\nctrl+wheel         spacing\n"
                "F                  frame the model\n1 2 3 4            front, top, side, iso\n"
                "P                  perspective / orthographic\nL                  lock patterns to the object\n"
                "S                  screenshot (shift: with the panels)\nR                  render at N x the window\n"
                "C                  copy the render command\nO                  open a file (or drop one)\n"
                "Tab                hide / show the panels\nH, F1              this help\nEsc                quit");
    ImGui::End();
  }
}

}  // namespace

void run_viewer(const ViewerOptions& o) {
  Viewer v(o);
  const auto [w0, h0] = scene::parse_size("--size", o.view.size);
  render::gl::GlfwContext window(w0, h0, "cycleshade-view: " + (v.scene.name.empty() ? "scene" : v.scene.name));
  window.make_current();
  render::gl::GlRenderer renderer(window);
  v.renderer = &renderer;
  renderer.keep_uploaded(&v.scene);  // uploaded once, not every frame
  // Our key callback first: ImGui's, installed next, calls it after its own.
  glfwSetWindowUserPointer(window.window(), &v);
  glfwSetKeyCallback(window.window(), [](GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->keys.emplace_back(key, mods);
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's directory
  ImGui_ImplGlfw_InitForOpenGL(window.window(), true);
  ImGui_ImplOpenGL3_Init("#version 450");
  std::cout << "cycleshade-view: " << renderer.device() << std::endl;
  // Files dropped on the window open as the model.
  glfwSetDropCallback(window.window(), [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0) static_cast<Viewer*>(glfwGetWindowUserPointer(w))->pending_open = paths[0];
  });

  while (!glfwWindowShouldClose(window.window())) {
    if (v.dirty || v.loader.busy()) glfwPollEvents();  // the progress bar moves while loading
    else glfwWaitEventsTimeout(v.pending_look ? 0.02 : 0.1);
    // The last look was drawn while a new one compiles: drawn again once its programs are linked.
    try {
      if (v.pending_look && renderer.programs_ready(v.scene, *v.pending_look)) v.pending_look.reset(), v.dirty = true;
    } catch (const std::exception& e) {  // the new look's programs failed: said, and the last look stays
      v.error = e.what();
      v.pending_look.reset();
    }
    if (v.quit) break;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.window(), &width, &height);
    if (width <= 0 || height <= 0) continue;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (!v.pending_open.empty()) open_model(v, std::exchange(v.pending_open, std::string()));
    finish_loading(v);
    v.area = view_area(width, height, v.panels_shown, kPanelWidth);
    frame_first_view(v);
    handle_input(v);
    if (v.panels_shown) panels(v, height);
    dialogs(v, width);
    actions(window.window(), renderer, v);
    if (v.dirty || v.texture.width() == 0) {
      // Half the resolution while dragging keeps big models responsive; full once still.
      const int scale = v.moving ? 2 : 1;
      v.pending_look.reset();
      try {
        const auto start = std::chrono::steady_clock::now();
        const int w = std::max(v.area.width / scale, 1), h = std::max(v.area.height / scale, 1);
        if (const render::RenderSettings s = frame_settings(v, w, h); drawn_on_the_gpu(v, s)) {
          // No read-back; a new look still compiling draws the last look until it is ready.
          if (!renderer.render_to_texture(v.scene, s, v.texture, false)) v.pending_look = s;
          renderer.finish();  // so that the ms shown are the frame's, not its submission's
          v.probe = render::Frame();
        } else {
          render::Frame f = render_frame(renderer, v, w, h);
          v.texture.upload(f);
          f.rgb.clear();  // the readout keeps the channels only
          v.probe = std::move(f);
        }
        v.frame_ms = 1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } catch (const std::exception& e) {
        v.error = e.what();
      }
      v.dirty = false;
    }
    const ViewRect& a = v.area;
    const bool flip = v.texture.bottom_up();  // drawn on the GPU: row 0 at the bottom
    ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(v.texture.id())),
                                             ImVec2(static_cast<float>(a.x), static_cast<float>(a.y)),
                                             ImVec2(static_cast<float>(a.x + a.width), static_cast<float>(a.y + a.height)),
                                             ImVec2(0, flip ? 1 : 0), ImVec2(1, flip ? 0 : 1));
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (std::exchange(v.window_shot, false)) save_window(v, width, height);
    glfwSwapBuffers(window.window());
  }
  v.texture.clear();  // while the window's context is current
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace cs::view
