#pragma once
// "Copy render command": the `cycleshade render` command line that reproduces the viewer's
// image: the request the viewer shows (what it was given, with the model it opened since)
// with what the viewer changed (camera, lock, light, shading, edges, size), written from
// the option table and rendered on the gl backend as the viewer does.
#include <optional>
#include <string>
#include <vector>

#include <cs/geom/camera.h>
#include <cs/scene/scene_request.h>

namespace cs::view {

// `s` quoted for a POSIX shell where it needs it.
[[nodiscard]] std::string shell_quoted(const std::string& s);

struct ViewState {
  geom::Camera camera;
  std::optional<geom::Camera> lock;  // lock patterns: the camera they are shaded from
  scene::ShadingRequest shading;     // its preset a file where the viewer's edits were saved to one
  core::Vec3 light{0.5, 0.7, 1.0};
  bool world_light = false;
  std::string edges = "none";
  bool aa = true;
  bool legend = false;  // the view shows legends (the viewer draws the scene's always): --legend
  int width = 800, height = 600;
};

// `shown` with the view state in place of its camera, light, shading, edges, aa, legend and size.
[[nodiscard]] scene::SceneRequest request_of(const scene::SceneRequest& shown, const ViewState& v);

// The command as arguments (the first is "cycleshade") and as one shell line.
[[nodiscard]] std::vector<std::string> render_arguments(const scene::SceneRequest& shown, const ViewState& v,
                                                        const std::string& output);
[[nodiscard]] std::string render_command_line(const scene::SceneRequest& shown, const ViewState& v,
                                              const std::string& output);

}  // namespace cs::view
