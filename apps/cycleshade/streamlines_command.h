#pragma once
#include <CLI/App.hpp>

namespace cs::app {

// `cycleshade streamlines FIELD`: field lines of a built-in field, written as .vtp or .csv.
void add_streamlines_command(CLI::App& parent);

}  // namespace cs::app
