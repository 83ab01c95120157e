#pragma once
// Direct volume rendering and maximum intensity projection of the scene's volumes on the
// cpu (the reference): along each primary ray, up to the nearest surface or curve.
#include <optional>
#include <vector>

#include <cs/core/shading_model.h>
#include <cs/geom/brick_mask.h>
#include <cs/geom/camera.h>
#include <cs/geom/scene.h>
#include <cs/render/render_settings.h>

namespace cs::render {

class VolumePass {
 public:
  // Marks, per DVR volume, the bricks where its transfer function is anywhere opaque.
  VolumePass(const geom::Scene& scene, const core::ShadingModel& model, const PatternFrame& pattern);

  // `behind`: the colour at the end of the ray (what lies at t_limit, or the background).
  // DVR: front-to-back compositing of the transfer function's colours, each sample shaded by
  // the model with the gradient as normal (faded out where the gradient is small), opacity
  // corrected for the step (1 - (1 - a)^step), the first sample jittered within a step
  // against wood-grain artefacts (by `jitter` in [0, 1) of a step: volume_jitter), rays
  // ending early once nearly opaque, and jumping across wholly transparent bricks (the
  // samples stay on their lattice, so the image is the same as without: gl does not skip).
  // MIP: the transfer function's colour at the largest value, blended by maximum with behind.
  [[nodiscard]] core::Rgb composite(const geom::Ray& ray, double t_limit, const core::Rgb& behind, double jitter) const;

 private:
  const geom::Scene& scene_;
  const core::ShadingModel& model_;
  PatternFrame pattern_;
  std::vector<std::optional<geom::BrickMask>> opaque_;  // per volume (DVR only)
};

// The start offset of sample k of pixel (x, y) (row 0 at the top) in [0, 1) of a step: an
// integer hash (PCG), so volume.frag finds the same offset bit for bit.
[[nodiscard]] double volume_jitter(int x, int y, int k);

}  // namespace cs::render
