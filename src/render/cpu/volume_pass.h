#pragma once
// Direct volume rendering and maximum intensity projection of the scene's volumes on the
// cpu (the reference): along each primary ray, up to the nearest surface.
#include <cs/core/shading_model.h>
#include <cs/geom/camera.h>
#include <cs/geom/scene.h>

namespace cs::render {

// `behind`: the colour at the end of the ray (the surface hit at t_limit, or the background).
// DVR: front-to-back compositing of the transfer function's colours, each sample shaded by
// `model` with the gradient as normal (faded out where the gradient is small), opacity
// corrected for the step (1 - (1 - a)^step), the first sample jittered within a step against
// wood-grain artefacts (by `jitter` in [0, 1) of a step: volume_jitter), rays ending early
// once nearly opaque.
// MIP: the transfer function's colour at the largest value, blended by maximum with behind.
[[nodiscard]] core::Rgb composite_volumes(const geom::Scene& scene, const geom::Ray& ray, double t_limit,
                                          const core::Rgb& behind, const core::ShadingModel& model,
                                          const core::Vec3& light, const core::Vec3& up, double jitter);

// The start offset of sample k of pixel (x, y) (row 0 at the top) in [0, 1) of a step: an
// integer hash (PCG), so volume.frag finds the same offset bit for bit.
[[nodiscard]] double volume_jitter(int x, int y, int k);

}  // namespace cs::render
