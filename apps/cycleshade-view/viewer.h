#pragma once
// The interactive viewer: a GLFW window showing the gl backend's image of the scene, Dear
// ImGui panels for the shading parameters, camera and light from the mouse and keys.
#include <string>
#include <vector>

#include <cs/scene/scene_request.h>

namespace cs::view {

struct ViewerOptions {
  scene::SceneRequest view;
  std::string screenshot_dir = ".";
};

// Runs until the window is closed (or Esc). Throws std::runtime_error with one line when
// no window can be opened.
void run_viewer(const ViewerOptions& o);

}  // namespace cs::view
