#pragma once
// The option table (cs/scene/option_table.h) registered with CLI11: the command line's only
// spelling of the scene, camera, shading, curve, flow, CAD and volume options.
#include <string>
#include <vector>

#include <CLI/App.hpp>

#include <cs/scene/option_table.h>

namespace cs::app {

// Registers the table's options of `groups` on `cmd`, each bound to its field of `request`
// (which must outlive the parse). Defaults show in --help where an option has one.
void add_options(CLI::App& cmd, scene::SceneRequest& request, const std::vector<scene::Group>& groups);
// The table's options of these flags ("--light") alone.
void add_options(CLI::App& cmd, scene::SceneRequest& request, const std::vector<std::string>& flags);

}  // namespace cs::app
