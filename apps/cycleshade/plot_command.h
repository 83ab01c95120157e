#pragma once
#include <CLI/App.hpp>

namespace cs::app {

// `cycleshade plot`: draws a preset's mapping functions and anti-aliasing table to PNG.
void add_plot_command(CLI::App& parent);

}  // namespace cs::app
