// cycleshade-view: the interactive viewer (docs/viewer.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli_options.h"
#include "usage_error.h"
#include "viewer.h"

int main(int argc, char** argv) {
  CLI::App app("cycleshade-view: turn a model and watch the cycle-shading stripes (H in the window for help)");
  cs::view::ViewerOptions o;
  cs::app::add_options(app, o.view, cs::scene::input_groups());
  app.add_option("--screenshot-dir", o.screenshot_dir, "Where S writes screenshots (and C names its output)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
    cs::view::run_viewer(o);
  } catch (const CLI::ParseError& e) {
    return cs::app::report_parse_error(app, e, "cycleshade-view");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cycleshade-view: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
