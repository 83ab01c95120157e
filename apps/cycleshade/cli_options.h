#pragma once
// The option table (cs/scene/option_table.h) registered with CLI11: the command line's only
// spelling of the scene, camera, shading, curve, flow, CAD and volume options.
#include <initializer_list>
#include <string>
#include <vector>

#include <CLI/App.hpp>

#include <cs/scene/option_table.h>

namespace cs::app {

// Registers the table's options of `groups` on `cmd`, each bound to its field of `request`
// (which must outlive the parse). Defaults show in --help where an option has one.
void add_options(CLI::App& cmd, scene::SceneRequest& request, std::initializer_list<scene::Group> groups);
// The table's options of these flags ("--light") alone.
void add_options(CLI::App& cmd, scene::SceneRequest& request, const std::vector<std::string>& flags);

// Every group but Output: what the viewer takes.
inline constexpr std::initializer_list<scene::Group> kViewGroups = {
    scene::Group::Scene, scene::Group::Camera,     scene::Group::Render, scene::Group::Shading,
    scene::Group::Cad,   scene::Group::Continuity, scene::Group::Curves, scene::Group::Flow,
    scene::Group::Volume, scene::Group::Study};

}  // namespace cs::app
