#include "plot_command.h"

#include <iostream>
#include <memory>

#include <cs/io/atomic_write.h>
#include <cs/io/image_writers.h>
#include <cs/render/mapping_plot.h>

#include <cs/scene/values.h>

#include "cli_options.h"

namespace cs::app {
namespace {

struct PlotOptions {
  std::string output = "mapping.png", size = "720x540";
  scene::SceneRequest request;  // its shading
  const scene::ShadingRequest& shading() const { return request.shading; }
};

void run_plot(const PlotOptions& o) {
  const auto [w, h] = scene::parse_size("--size", o.size);
  if (w < 64 || h < 96)
    throw std::invalid_argument("--size: a plot needs at least 64x96 pixels (width at least 64, height at least 96), got " +
                                o.size);
  if (o.shading().preset_is_file()) io::ensure_not_same_file(o.output, o.shading().preset);
  const core::ShadingParams params = o.shading().resolve();
  const render::PlotImage img = render::plot_mapping_functions(params, w, h);
  io::write_png(o.output, img.width, img.height, img.rgb);
  std::cout << o.output << "\n";
}

}  // namespace

void add_plot_command(CLI::App& parent) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "plot",
      "Plot g_c (top) and g_h (middle) over [0, 180] degrees, grid every 30 degrees, black the "
      "raw sum and red/green/blue the colour channels; bottom: the anti-aliasing table of g_c, "
      "alpha to the right, level downwards");
  cmd->add_option("-o,--output", o->output, "Output PNG")->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  add_options(*cmd, o->request, {scene::Group::Shading});
  cmd->callback([o] { run_plot(*o); });
}

}  // namespace cs::app
