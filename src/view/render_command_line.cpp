#include "cs/view/render_command_line.h"

#include <cs/core/math.h>
#include <cs/scene/option_table.h>
#include <cs/scene/values.h>

namespace cs::view {
namespace {

std::string vec3(const core::Vec3& v) {
  return scene::exact_number(v.x) + "," + scene::exact_number(v.y) + "," + scene::exact_number(v.z);
}

}  // namespace

std::string shell_quoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./,=:+") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

scene::SceneRequest request_of(const scene::SceneRequest& shown, const ViewState& v) {
  scene::SceneRequest r = shown;
  const geom::Camera& c = v.camera;
  r.camera_file.clear(), r.view.clear(), r.zoom.reset();  // the camera is given in full
  r.eye = vec3(c.eye), r.target = vec3(c.target), r.up = vec3(c.up);
  r.fov.reset(), r.ortho.reset();
  if (c.projection == geom::Projection::Orthographic) r.ortho = c.view_height;
  else r.fov = core::degrees(c.fov_y);
  r.lock_eye.clear(), r.lock_target.clear(), r.lock_up.clear(), r.lock_ortho = false;
  if (v.lock) {
    r.lock_eye = vec3(v.lock->eye), r.lock_target = vec3(v.lock->target), r.lock_up = vec3(v.lock->up);
    r.lock_ortho = v.lock->projection == geom::Projection::Orthographic;
  }
  r.light = vec3(v.light);
  r.world_light = v.world_light;
  r.edges = v.edges;
  r.shading = v.shading;
  r.shading.save_preset.clear();
  r.aa = v.aa ? "on" : "off";
  r.analysis.legend = v.legend;
  r.size = std::to_string(v.width) + "x" + std::to_string(v.height);
  r.verbose = false;
  return r;
}

std::vector<std::string> render_arguments(const scene::SceneRequest& shown, const ViewState& v,
                                          const std::string& output) {
  const scene::SceneRequest r = request_of(shown, v);
  std::vector<std::string> out{"cycleshade", "render"};
  for (std::string& a : scene::to_arguments(r)) out.push_back(std::move(a));
  // Said even where they are the defaults, so the command shows what it draws.
  const auto say = [&](const char* flag, const std::string& value) {
    for (const std::string& a : out)
      if (a == flag) return;
    out.insert(out.end(), {flag, value});
  };
  say("--light", r.light);
  say("--preset", r.shading.preset);
  say("--aa", r.aa);
  say("--size", r.size);
  out.insert(out.end(), {"--backend", "gl", "-o", output});
  return out;
}

std::string render_command_line(const scene::SceneRequest& shown, const ViewState& v, const std::string& output) {
  std::string line;
  for (const std::string& a : render_arguments(shown, v, output)) line += (line.empty() ? "" : " ") + shell_quoted(a);
  return line;
}

}  // namespace cs::view
