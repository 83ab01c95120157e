#pragma once
// The one renderer interface; backends are picked by name at run time.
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
};

// "cpu"; throws std::runtime_error naming the backends that exist for anything else.
[[nodiscard]] std::unique_ptr<Renderer> make_renderer(const std::string& backend);
[[nodiscard]] std::vector<std::string> backend_names();

}  // namespace cs::render
