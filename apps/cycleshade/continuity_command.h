#pragma once
#include <CLI/App.hpp>

namespace cs::app {

// `cycleshade continuity PART`: the table of a CAD part's edges by continuity class.
void add_continuity_command(CLI::App& parent);

}  // namespace cs::app
