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
#include <utility>

#include <cs/core/mapping_function.h>
#include <cs/core/presets.h>
#include <cs/geom/camera.h>
#include <cs/io/image_writers.h>
#include <cs/render/line_overlay.h>
#include "gl/gl_renderer.h"
#include "gl/glfw_context.h"

#include "cli_values.h"
#include "orbit_camera.h"
#include "render_command_line.h"

namespace cs::view {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The scene, what the panels edit, and the image last drawn.
struct Viewer {
  const ViewerOptions& options;
  app::ViewOptions view;          // as given, MODEL replaced by what was opened since
  std::vector<std::string> args;  // likewise, for the render command
  geom::Scene scene;
  render::RenderSettings settings;
  app::ShadingOptions shading;
  OrbitCamera camera;
  bool dirty = true, moving = false, show_help = false;
  std::string error;     // the last problem, shown in the panel
  std::string message;   // the last screenshot or command
  double frame_ms = 0;
  int shots = 0;
  GLuint texture = 0;
  int texture_width = 0, texture_height = 0;
  char open_path[1024] = "";
  bool focus_open = false;
  bool window_shot = false;  // shift+S: the whole window, panels included, after drawing
  bool shot = false, command = false;  // S, C
  bool enter = false;  // Enter pressed this frame (a field's press may fall within one slow frame)
  // Keys pressed since the last frame (key, mods), from GLFW's callback: a press and its
  // release within one slow frame would be lost to a per-frame look at the keys.
  std::vector<std::pair<int, int>> keys;
  std::string pending_open;  // a file dropped on the window

  explicit Viewer(const ViewerOptions& o) : options(o), view(o.view), args(o.args), shading(o.view.shading) {
    scene = app::make_scene(view);
    settings = app::make_settings(view, scene);
    camera = OrbitCamera::from(settings.camera);
  }
};

// Opens `file` in place of the current model; on failure keeps the scene and says why.
void open_model(Viewer& v, const std::string& file) {
  app::ViewOptions next = v.view;
  next.model = file;
  next.scene.clear();
  try {
    geom::Scene scene = app::make_scene(next);
    render::RenderSettings settings = app::make_settings(next, scene);
    v.scene = std::move(scene);
    v.settings.camera = settings.camera;
    v.camera = OrbitCamera::from(settings.camera);
    // The render command names the new model where the old one stood (or in --scene's place).
    std::vector<std::string> args =
        v.view.model.empty() ? without_options(v.args, {"--scene"}, {}) : v.args;
    bool replaced = false;
    for (std::string& a : args)
      if (!v.view.model.empty() && a == v.view.model && !replaced) a = file, replaced = true;
    if (!replaced) args.insert(args.begin(), file);
    v.args = std::move(args);
    v.view = std::move(next);
    v.error.clear();
    v.message = "opened " + file;
    v.dirty = true;
  } catch (const std::exception& e) {
    v.error = e.what();
    if (v.error.find(file) == std::string::npos) v.error = file + ": " + v.error;
    std::cerr << "cycleshade-view: error: " << v.error << std::endl;
  }
}

// The view state as `render` takes it: camera, shading options, size.
ViewState state_of(const Viewer& v, int width, int height) {
  ViewState s;
  s.camera = v.camera.camera();
  s.shading = v.shading;
  s.aa = v.settings.aa;
  s.width = width, s.height = height;
  return s;
}

// Renders the scene at width x height (the window's size, or less while moving).
render::Frame render_frame(render::Renderer& r, Viewer& v, int width, int height) {
  render::RenderSettings s = v.settings;
  s.width = width, s.height = height;
  s.camera = v.camera.camera();
  s.shading = v.shading.resolve();
  s.aovs.clear();
  if (auto e = render::validate(s); !e.empty()) throw std::invalid_argument(e);
  return render::render_with_lines(r, v.scene, s, app::line_style(v.scene));
}

void upload(Viewer& v, const render::Frame& f) {
  if (!v.texture || v.texture_width != f.width || v.texture_height != f.height) {
    glDeleteTextures(1, &v.texture);
    glCreateTextures(GL_TEXTURE_2D, 1, &v.texture);
    glTextureStorage2D(v.texture, 1, GL_RGB32F, f.width, f.height);
    glTextureParameteri(v.texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(v.texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    v.texture_width = f.width, v.texture_height = f.height;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(v.texture, 0, 0, 0, f.width, f.height, GL_RGB, GL_FLOAT, f.rgb.data());
}

// Mouse and keys the panels do not take: orbit, pan, zoom; ctrl+wheel steers the spacing.
void handle_input(Viewer& v, int height) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool dragging = !io.WantCaptureMouse && (ImGui::IsMouseDown(0) || ImGui::IsMouseDown(2));
  if (dragging && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    if (ImGui::IsMouseDown(2) || io.KeyShift) v.camera.pan(io.MouseDelta.x, io.MouseDelta.y, height);
    else v.camera.orbit(io.MouseDelta.x, io.MouseDelta.y, height);
    v.dirty = true;
  }
  if (v.moving && !dragging) v.dirty = true;  // full quality once still
  v.moving = dragging;
  if (!io.WantCaptureMouse && io.MouseWheel != 0) {
    if (io.KeyCtrl) {
      const double spacing = v.shading.resolve().cycle.g.spacing * 180 / kPi;
      v.shading.spacing = std::clamp(spacing * std::pow(1.1, io.MouseWheel), 0.5, 180.0);
    } else {
      v.camera.zoom(io.MouseWheel);
    }
    v.dirty = true;
  }
  const std::vector<std::pair<int, int>> keys = std::exchange(v.keys, {});
  v.enter = false;
  for (const auto& k : keys) v.enter = v.enter || k.first == GLFW_KEY_ENTER || k.first == GLFW_KEY_KP_ENTER;
  if (io.WantCaptureKeyboard) return;  // typed into a field
  for (const auto& [key, mods] : keys) {
    switch (key) {
      case GLFW_KEY_F: v.camera.frame(v.scene.bounds()), v.dirty = true; break;
      case GLFW_KEY_1: v.camera.look_from(StandardView::Front), v.dirty = true; break;
      case GLFW_KEY_2: v.camera.look_from(StandardView::Top), v.dirty = true; break;
      case GLFW_KEY_3: v.camera.look_from(StandardView::Side), v.dirty = true; break;
      case GLFW_KEY_4: v.camera.look_from(StandardView::Iso), v.dirty = true; break;
      case GLFW_KEY_P: v.camera.orthographic = !v.camera.orthographic, v.dirty = true; break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1: v.show_help = !v.show_help; break;
      case GLFW_KEY_S: ((mods & GLFW_MOD_SHIFT) ? v.window_shot : v.shot) = true; break;
      case GLFW_KEY_C: v.command = true; break;
      case GLFW_KEY_O: v.focus_open = true; break;
      default: break;
    }
  }
}

void screenshot(render::Renderer& r, Viewer& v, int width, int height) {
  const std::filesystem::path file =
      std::filesystem::path(v.options.screenshot_dir) / ("cycleshade-view-" + std::to_string(++v.shots) + ".png");
  const render::Frame f = render_frame(r, v, width, height);
  io::write_png(file, f.width, f.height, f.rgb);
  v.message = file.string();
  std::cout << "screenshot " << file.string() << std::endl;
}

void copy_command(GLFWwindow* window, Viewer& v, int width, int height) {
  const std::string file =
      (std::filesystem::path(v.options.screenshot_dir) / ("cycleshade-render-" + std::to_string(v.shots + 1) + ".png"))
          .string();
  const std::string line = render_command_line(v.args, state_of(v, width, height), file);
  glfwSetClipboardString(window, line.c_str());
  v.message = "copied: " + line;
  std::cout << "command " << line << std::endl;
}

// The window as drawn, panels included (rows bottom-up in GL, top-down in the PNG).
void save_window(Viewer& v, int width, int height) {
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * 3), rgb(pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_FLOAT, pixels.data());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row), row,
                rgb.begin() + static_cast<std::ptrdiff_t>(y * row));
  const std::filesystem::path file =
      std::filesystem::path(v.options.screenshot_dir) / ("cycleshade-view-window-" + std::to_string(++v.shots) + ".png");
  io::write_png(file, width, height, rgb);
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

void panels(GLFWwindow* window, render::Renderer& r, Viewer& v, int width, int height) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Shading", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  core::ShadingParams p;
  try {
    p = v.shading.resolve();
  } catch (const std::exception& e) {
    v.error = e.what();
    p = *core::preset("default");
  }
  bool changed = false;
  // The spacing first: the one parameter the user must steer (ctrl+wheel over the view).
  ImGui::SetNextItemWidth(-70);
  changed |= angle_slider("spacing", v.shading.spacing, p.cycle.g.spacing, 1.0f, 90.0f);
  changed |= combo("preset", v.shading.preset, core::preset_names(), "default");
  changed |= combo("mode", v.shading.mode, {"phong", "coolwarm", "cycle", "hatched"}, "(preset's)");
  changed |= angle_slider("width", v.shading.width, p.cycle.g.profile.width, 0.1f, 90.0f);
  changed |= combo("profile", v.shading.profile, {"gauss", "hat", "box", "ramp"}, "(preset's)");
  if (p.pattern == core::Pattern::Hatched) {
    changed |= angle_slider("hatch spacing", v.shading.hspacing, p.hatch.g.spacing, 1.0f, 90.0f);
    changed |= angle_slider("hatch width", v.shading.hwidth, p.hatch.g.profile.width, 0.1f, 90.0f);
  }
  changed |= ImGui::Checkbox("anti-aliasing", &v.settings.aa);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("silhouettes", &v.shading.silhouettes);
  plot_mapping(p);
  if (ImGui::Button("Screenshot (S)") || std::exchange(v.shot, false)) {
    try {
      screenshot(r, v, width, height);
    } catch (const std::exception& e) {
      v.error = e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Copy render command (C)") || std::exchange(v.command, false))
    copy_command(window, v, width, height);
  ImGui::SetNextItemWidth(-70);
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
  ImGui::Text("%s  %dx%d  %.0f ms a frame", v.moving ? "moving: half resolution" : "still", width, height, v.frame_ms);
  if (!v.message.empty()) ImGui::TextWrapped("%s", v.message.c_str());
  if (!v.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", v.error.c_str());
  ImGui::TextDisabled("H: help");
  ImGui::End();
  if (changed) v.dirty = true, v.error.clear();

  if (v.show_help) {
    ImGui::SetNextWindowPos(ImVec2(static_cast<float>(width) - 330, 8), ImGuiCond_Always);
    ImGui::Begin("Help", &v.show_help, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("left drag         orbit\nshift+left, middle  pan\nwheel             zoom\nctrl+wheel        spacing\n"
                "F                 frame the model\n1 2 3 4           front, top, side, iso\n"
                "P                 perspective / orthographic\nS                 screenshot (shift: with the panels)\n"
                "C                 copy the render command\nO                 open a file (or drop one)\n"
                "H, F1             this help\nEsc               quit");
    ImGui::End();
  }
}

}  // namespace

void run_viewer(const ViewerOptions& o) {
  Viewer v(o);
  const auto [w0, h0] = app::parse_size("--size", o.view.size);
  render::gl::GlfwContext window(w0, h0, "cycleshade-view: " + (v.scene.name.empty() ? "scene" : v.scene.name));
  window.make_current();
  render::gl::GlRenderer renderer(window);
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
    if (v.dirty) glfwPollEvents();
    else glfwWaitEventsTimeout(0.1);
    if (glfwGetKey(window.window(), GLFW_KEY_ESCAPE) == GLFW_PRESS) break;
    int width = 0, height = 0;
    glfwGetFramebufferSize(window.window(), &width, &height);
    if (width <= 0 || height <= 0) continue;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (!v.pending_open.empty()) open_model(v, std::exchange(v.pending_open, std::string()));
    handle_input(v, height);
    panels(window.window(), renderer, v, width, height);
    if (v.dirty || v.texture_width == 0) {
      // Half the resolution while dragging keeps big models responsive; full once still.
      const int scale = v.moving ? 2 : 1;
      try {
        const auto start = std::chrono::steady_clock::now();
        upload(v, render_frame(renderer, v, std::max(width / scale, 1), std::max(height / scale, 1)));
        v.frame_ms = 1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } catch (const std::exception& e) {
        v.error = e.what();
      }
      v.dirty = false;
    }
    ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(v.texture)),
                                             ImVec2(0, 0), ImVec2(static_cast<float>(width), static_cast<float>(height)));
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (std::exchange(v.window_shot, false)) save_window(v, width, height);
    glfwSwapBuffers(window.window());
  }
  glDeleteTextures(1, &v.texture);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

}  // namespace cs::view
