#pragma once
// The reference renderer: rays cast through every pixel, analytic surfaces intersected
// exactly, meshes through Embree, rows in parallel with TBB, every sample shaded by core.
#include "cs/render/renderer.h"

namespace cs::render {

class CpuRenderer : public Renderer {
 public:
  [[nodiscard]] Frame render(const geom::Scene& scene, const RenderSettings& settings) override;
  [[nodiscard]] std::string backend() const override { return "cpu"; }
  [[nodiscard]] std::string device() const override { return "embree"; }
  [[nodiscard]] std::vector<double> frame_seconds(const geom::Scene& scene, const RenderSettings& settings, int warmup,
                                         int frames) override;
};

}  // namespace cs::render
