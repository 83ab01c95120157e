#pragma once
// What a picture gets drawn over it after the renderer, for every program and the Python
// module alike: the CAD edges' numbers (--edge-labels) and the legends (--legend), through
// cs::report's drawing.
#include <string>
#include <vector>

#include <cs/geom/scene.h>
#include <cs/render/frame.h>
#include <cs/render/render_settings.h>

#include "cs/scene/scene_request.h"

namespace cs::scene {

// Why `o`'s annotations cannot be drawn for `scene` (a legend with nothing to explain), or
// empty. Call it before rendering.
[[nodiscard]] std::string annotation_problem(const SceneRequest& o, const geom::Scene& scene,
                                             const render::RenderSettings& settings);

// Draws `o`'s annotations into `frame` (rendered with `settings`, which render_settings made:
// it holds the depth channel that hides labels behind the part; that channel is dropped
// again where `o` did not ask for it). Returns the warnings (a legend that did not fit).
[[nodiscard]] std::vector<std::string> annotate(render::Frame& frame, const SceneRequest& o, const geom::Scene& scene,
                                                const render::RenderSettings& settings);

}  // namespace cs::scene
