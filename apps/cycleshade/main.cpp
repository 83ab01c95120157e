// cycleshade: the command line. Subcommands live in their own files; this one only
// dispatches and turns every failure into one line on stderr and a non-zero exit.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "bench_command.h"
#include "continuity_command.h"
#include "paraview_preset_command.h"
#include "plot_command.h"
#include "render_command.h"
#include "streamlines_command.h"
#include "usage_error.h"
#include "study_analyze_command.h"

int main(int argc, char** argv) {
  CLI::App app{"cycleshade: cycle shading and hatched cycle shading (Weiskopf & Hauser 2005)"};
  app.require_subcommand(1);
  cs::app::add_render_command(app);
  cs::app::add_plot_command(app);
  cs::app::add_bench_command(app);
  cs::app::add_continuity_command(app);
  cs::app::add_streamlines_command(app);
  cs::app::add_study_analyze_command(app);
  cs::app::add_paraview_preset_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cs::app::report_parse_error(app, e, "cycleshade");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cycleshade: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
