#pragma once
// The one renderer interface; backends are picked by name at run time.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <cs/geom/scene.h>

#include "cs/render/frame.h"
#include "cs/render/render_settings.h"

namespace cs::render {

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Renders the scene; throws std::runtime_error with a one-line message on failure.
  // `settings` must pass validate().
  [[nodiscard]] virtual Frame render(const geom::Scene& scene, const RenderSettings& settings) = 0;
  // The backend's name ("cpu") and what actually renders ("embree", a GL_RENDERER string).
  [[nodiscard]] virtual std::string backend() const = 0;
  [[nodiscard]] virtual std::string device() const = 0;
  // Keeps `scene`'s prepared geometry (gl: its buffers on the GPU) from its next render()
  // on, until called again (nullptr: none), so that many frames of one scene upload it
  // once. The caller must not change or destroy the scene meanwhile without calling this
  // first. The cpu backend prepares each frame and ignores it.
  virtual void keep_uploaded(const geom::Scene* scene) { (void)scene; }
  // How often scene geometry has been uploaded so far (gl; 0 for cpu).
  [[nodiscard]] virtual std::size_t scene_uploads() const { return 0; }
  // Wall-clock seconds of each of `frames` frames (sample 0, no read-back) after `warmup`
  // untimed ones; scene set-up (uploads, BVH builds) happens once, outside. Each frame is
  // timed to its completion (gl: a finish after every
  // frame, so that no frame gains from work the driver would skip or overlap).
  [[nodiscard]] virtual std::vector<double> frame_seconds(const geom::Scene& scene, const RenderSettings& settings,
                                                          int warmup, int frames) = 0;
  // The speed of light on this backend's device (bench's floor scenario): seconds of each of
  // `frames` frames, after `warmup`, of a minimal program that shades a full-screen triangle
  // with the quad scenario's formulas (settings.shading's pattern: none, cycle or hatched;
  // a Gaussian g summed directly) into an 8-bit target, each timed to its completion. Empty
  // where the backend has no such program (cpu).
  [[nodiscard]] virtual std::vector<double> floor_frame_seconds(const RenderSettings& settings, int warmup,
                                                                int frames) {
    (void)settings, (void)warmup, (void)frames;
    return {};
  }
};

// "cpu", "gl" (OpenGL 4.5, headless through EGL) or "auto" (gl where a context can be made,
// else cpu, saying why in `note`). Throws std::runtime_error with one line for an unknown
// name or an unavailable backend.
[[nodiscard]] std::unique_ptr<Renderer> make_renderer(const std::string& backend, std::string* note = nullptr);
[[nodiscard]] std::vector<std::string> backend_names();

}  // namespace cs::render
