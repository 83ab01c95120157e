#include "render_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <cs/io/atomic_write.h>
#include <cs/io/file_extension.h>
#include <cs/io/image_writers.h>
#include <cs/io/io_error.h>
#include <cs/io/preset_json.h>
#include <cs/render/line_overlay.h>
#include <cs/render/renderer.h>
#include <cs/render/transparent_background.h>

#include <cs/scene/annotations.h>
#include <cs/scene/scene_request.h>
#include <cs/scene/values.h>

#include "cli_options.h"
#include "terminal_reporter.h"


namespace cs::app {
namespace fs = std::filesystem;
namespace {

struct RenderOptions {
  scene::SceneRequest view;
  std::string output, aov_out, backend = "cpu";
};

// Fails before any work if `file` could not be written, or is one of the inputs.
void check_output(const std::string& option, const fs::path& file, const std::vector<std::string>& extensions,
                  const scene::SceneRequest& o) {
  const std::string ext = io::lower_extension(file);
  bool ok = false;
  for (const auto& e : extensions) ok = ok || ext == e;
  if (!ok) throw std::invalid_argument(option + ": " + file.string() + ": expected a file ending in " + scene::join(extensions));
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw io::IoError(file, "directory does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw io::IoError(file, "directory is not writable");
  if (fs::is_directory(file, ec)) throw io::IoError(file, "is a directory");
  if (!o.model.empty()) io::ensure_not_same_file(file, o.model);
  if (o.shading.preset_is_file()) io::ensure_not_same_file(file, o.shading.preset);
}

void run_render(const RenderOptions& r) {
  const scene::SceneRequest& o = r.view;
  const fs::path output = r.output.empty() ? fs::path(scene::output_stem(o) + ".png") : fs::path(r.output);
  check_output("-o", output, {".png"}, o);
  if (o.aov_list.empty() != r.aov_out.empty())
    throw std::invalid_argument("--aov and --aov-out go together");
  if (!r.aov_out.empty()) check_output("--aov-out", r.aov_out, {".npy", ".exr"}, o);
  if (!o.shading.save_preset.empty()) check_output("--save-preset", o.shading.save_preset, {".json"}, o);

  TerminalReporter reporter("cycleshade", o.verbose);
  geom::Scene scene = scene::load_scene(o, reporter);
  render::RenderSettings settings = scene::render_settings(o, scene);
  if (const std::string problem = scene::annotation_problem(o, scene, settings); !problem.empty())
    throw std::invalid_argument(problem);
  for (const std::string& w : core::shading_warnings(settings.shading)) reporter.message(scene::Level::Warning, w);
  settings.progress = scene::progress_of(reporter, "rendering");
  std::string note;
  auto renderer = render::make_renderer(r.backend, &note);
  if (!note.empty()) std::fprintf(stderr, "cycleshade: note: %s\n", note.c_str());
  const auto start = std::chrono::steady_clock::now();
  render::Frame frame = scene::background(o).transparent
                            ? render::render_transparent(*renderer, scene, settings, scene::line_style(scene))
                            : render::render_with_lines(*renderer, scene, settings, scene::line_style(scene));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.verbose) {
    std::fprintf(stderr, "%s (%s): %dx%d, %d spp, %.3f s\n", renderer->backend().c_str(),
                 renderer->device().c_str(), frame.width, frame.height, settings.spp, seconds);
    std::fprintf(stderr, "camera: %s\n", scene::camera_arguments(settings.camera).c_str());
  }

  if (renderer->backend() == "gl" && scene.exact_normals && settings.analysis.kind == core::AnalysisKind::Curvature)
    reporter.message(scene::Level::Note, "the gl backend interpolates a CAD part's curvature between the B-rep's "
                                         "values at the vertices; --backend cpu evaluates it at every pixel");
  if (frame.analysis_range)
    reporter.message(scene::Level::Note, scene::range_note(settings.analysis, *frame.analysis_range));
  for (const std::string& w : scene::annotate(frame, o, scene, settings)) reporter.message(scene::Level::Warning, w);
  if (!frame.alpha.empty()) io::write_png_rgba(output, frame.width, frame.height, frame.rgb, frame.alpha);
  else io::write_png(output, frame.width, frame.height, frame.rgb);
  std::cout << output.string() << "\n";
  if (!r.aov_out.empty()) {
    const fs::path aov(r.aov_out);
    if (aov.extension() == ".exr") {
      std::vector<std::string> names;
      for (render::Aov a : frame.aovs) names.push_back(render::to_string(a));
      io::write_exr(aov, frame.width, frame.height, names, frame.aov_data);
    } else {
      io::write_npy(aov, frame.width, frame.height, static_cast<int>(frame.aovs.size()), frame.aov_data);
    }
    std::cout << aov.string() << "\n";
  }
  if (!o.shading.save_preset.empty()) {
    io::write_preset_file(o.shading.save_preset, settings.shading);
    std::cout << o.shading.save_preset << "\n";
  }
}

}  // namespace

void add_render_command(CLI::App& parent) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = parent.add_subcommand("render", "Render a model or a built-in scene to PNG (and AOVs)");
  add_options(*cmd, o->view, scene::all_groups());
  cmd->add_option("-o,--output", o->output, "Output PNG (default SCENE.png); written atomically");
  cmd->add_option("--backend", o->backend,
                  "Renderer: " + scene::join(render::backend_names()) +
                      " (auto: gl where an OpenGL 4.5 context can be made, else cpu; --verbose names it)")
      ->capture_default_str();
  cmd->add_option("--aov-out", o->aov_out, "AOV file: .npy (H, W, C float32) or .exr (named channels)");
  cmd->add_flag("-v,--verbose", o->view.verbose, "Report the renderer and timing");
  cmd->callback([o] { run_render(*o); });
}

}  // namespace cs::app
