#pragma once
// "Copy render command": the `cycleshade render` command line that reproduces the viewer's
// image: the viewer's own arguments with what it changed replaced (camera, shading, size),
// rendered on the gl backend as the viewer does.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <cs/geom/camera.h>

#include "shading_options.h"

namespace cs::view {

// `args` without the options named in `with_value` ("--opt VALUE" or "--opt=VALUE") and
// in `flags` ("--opt").
[[nodiscard]] std::vector<std::string> without_options(const std::vector<std::string>& args,
                                                       const std::set<std::string>& with_value,
                                                       const std::set<std::string>& flags);

// `s` quoted for a POSIX shell where it needs it.
[[nodiscard]] std::string shell_quoted(const std::string& s);

struct ViewState {
  geom::Camera camera;
  std::optional<geom::Camera> lock;  // lock patterns: the camera they are shaded from
  app::ShadingOptions shading;  // its preset a file where the viewer's edits were saved to one
  core::Vec3 light{0.5, 0.7, 1.0};
  bool world_light = false;
  std::string edges = "none";
  bool aa = true;
  int width = 800, height = 600;
};

// The command as arguments (the first is "cycleshade") and as one shell line.
[[nodiscard]] std::vector<std::string> render_arguments(const std::vector<std::string>& viewer_args, const ViewState& v,
                                                        const std::string& output);
[[nodiscard]] std::string render_command_line(const std::vector<std::string>& viewer_args, const ViewState& v,
                                              const std::string& output);

}  // namespace cs::view
