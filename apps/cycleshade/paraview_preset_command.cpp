#include "paraview_preset_command.h"

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include <cs/io/atomic_write.h>
#include <cs/render/paraview_shaders.h>

#include <cs/scene/scene_request.h>
#include <cs/scene/values.h>

#include "cli_options.h"

namespace cs::app {
namespace {

struct ParaViewPresetOptions {
  std::string output = "cycleshade-paraview.json";
  bool lines = false;
  scene::SceneRequest request;  // its shading, light and anti-aliasing
  const scene::ShadingRequest& shading() const { return request.shading; }
};

void run_paraview_preset(const ParaViewPresetOptions& o) {
  if (o.shading().preset_is_file()) io::ensure_not_same_file(o.output, o.shading().preset);
  render::ParaViewShading s;
  s.params = o.shading().resolve();
  // The light and anti-aliasing as `render` takes them (camera space, as the preset keeps it).
  const render::RenderSettings settings = scene::render_settings(o.request, geom::Scene{});
  s.light = settings.light.direction;
  s.aa_spacing_px = settings.aa ? settings.aa_min_spacing_px : 0.0;
  nlohmann::json j = nlohmann::json::array();
  for (const render::ShaderReplacement& r :
       o.lines ? render::paraview_line_replacements(s) : render::paraview_surface_replacements(s))
    j.push_back({{"type", r.type}, {"original", r.original}, {"replacement", r.replacement}});
  io::write_text_atomically(o.output, j.dump(2) + "\n", "ParaView preset");
  std::cout << o.output << "\n";
}

}  // namespace

void add_paraview_preset_command(CLI::App& parent) {
  auto o = std::make_shared<ParaViewPresetOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "paraview-preset",
      std::string("Write a preset as shader replacements for ParaView ") + render::kParaViewVersion +
          " (the representation's Shader Replacements property; docs/paraview.md)");
  cmd->add_option("-o,--output", o->output, "Output JSON")->capture_default_str();
  add_options(*cmd, o->request, std::vector<std::string>{"--light", "--aa", "--aa-spacing"});
  cmd->add_flag("--lines", o->lines,
                "For lines (streamlines) whose point normals are their unit tangents: Eq. 7 and 8 "
                "(docs/paraview.md)");
  add_options(*cmd, o->request, {scene::Group::Shading});
  cmd->callback([o] { run_paraview_preset(*o); });
}

}  // namespace cs::app
