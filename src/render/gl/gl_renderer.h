#pragma once
// The OpenGL 4.5 backend: analytic surfaces as ray-cast impostors in a full-screen pass,
// meshes rasterised, both shaded per pixel by the GLSL twin of core.
#include <memory>

#include "cs/render/renderer.h"

namespace cs::render::gl {

class GlContext;
class FrameTexture;

class GlRenderer : public Renderer {
 public:
  // Makes its own headless context; throws std::runtime_error (see create_headless_context).
  GlRenderer();
  // Renders in `context` (a window's, which must outlive the renderer): the viewer's.
  explicit GlRenderer(GlContext& context);
  ~GlRenderer() override;
  [[nodiscard]] Frame render(const geom::Scene& scene, const RenderSettings& settings) override;
  [[nodiscard]] std::string backend() const override { return "gl"; }
  [[nodiscard]] std::string device() const override;
  // Keeps `scene`'s geometry on the GPU from its next render() on, until called again
  // (nullptr: none): the viewer draws one model many times. The caller must not change or
  // destroy the scene meanwhile without calling this first.
  void keep_uploaded(const geom::Scene* scene) override;
  [[nodiscard]] std::size_t scene_uploads() const override;
  // The minimal program of glsl/shaders/floor.frag (floor_frames.cpp).
  [[nodiscard]] std::vector<double> floor_frame_seconds(const RenderSettings& settings, int warmup,
                                                        int frames) override;
  // Draws `settings` into `target` on the GPU (rows bottom-up, opaque, the samples averaged):
  // the viewer's frame, with no read-back. Only for what the GPU draws alone
  // (renders_to_texture); throws std::invalid_argument otherwise. Returns true. With
  // `wait_for_programs` false, where the programs `settings` needs are still compiling (on a
  // driver that compiles in parallel), the frame is drawn in the look of the last frame this
  // drew (its shading, table and anti-aliasing; the new view and size) and false returned:
  // draw again until true, so that a new look never stalls a frame.
  bool render_to_texture(const geom::Scene& scene, const RenderSettings& settings, FrameTexture& target,
                         bool wait_for_programs = true);
  // Whether the programs that drawing `scene` with `settings` needs are linked (starting
  // them if not; does not wait): where render_to_texture drew the last look, when to draw again.
  [[nodiscard]] bool programs_ready(const geom::Scene& scene, const RenderSettings& settings);
  // For tests on drivers that compile before returning: see ProgramCache::delay_for_testing.
  void delay_programs_for_testing(int polls);
  // Waits until the GPU has drawn everything asked of it (glFinish): for timing a frame.
  void finish();
  // No AOVs and no analysis map (whose colours core computes from the read-back channels).
  [[nodiscard]] static bool renders_to_texture(const RenderSettings& settings);
  // How many programs were started so far (compiled, or compiling where the driver does it
  // in parallel): one per shader variant and kind drawn or asked about
  // (glsl/shader_variant.h), kept for the renderer's life.
  [[nodiscard]] std::size_t programs_built() const;
  [[nodiscard]] std::vector<double> frame_seconds(const geom::Scene& scene, const RenderSettings& settings, int warmup,
                                         int frames) override;

 private:
  struct State;
  class Prepared;
  std::unique_ptr<GlContext> owned_;
  GlContext* context_;
  std::unique_ptr<State> state_;
};

}  // namespace cs::render::gl
