#include <stdexcept>

#include "cpu/cpu_renderer.h"
#include "cs/render/renderer.h"

namespace cs::render {

std::vector<std::string> backend_names() { return {"cpu"}; }

std::unique_ptr<Renderer> make_renderer(const std::string& backend) {
  if (backend == "cpu") return std::make_unique<CpuRenderer>();
  std::string known;
  for (const auto& n : backend_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown backend '" + backend + "' (available: " + known + ")");
}

}  // namespace cs::render
