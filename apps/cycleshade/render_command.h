#pragma once
#include <CLI/App.hpp>

namespace cs::app {

// `cycleshade render`: registers its options on `parent`; the callback runs the command.
void add_render_command(CLI::App& parent);

}  // namespace cs::app
