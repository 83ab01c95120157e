#include "cs/scene/annotations.h"

#include <algorithm>

#include <cs/report/edge_labels.h>
#include <cs/report/legend.h>

namespace cs::scene {

std::string annotation_problem(const SceneRequest& o, const geom::Scene& scene, const render::RenderSettings& settings) {
  return o.analysis.legend ? report::legend_problem(scene, settings.analysis) : std::string();
}

std::vector<std::string> annotate(render::Frame& frame, const SceneRequest& o, const geom::Scene& scene,
                                  const render::RenderSettings& settings) {
  std::vector<std::string> warnings;
  if (o.edge_labels) {  // over the lines, under the legends; hidden ones known from the depth
    report::SurfaceDepth depth;
    const auto it = std::find(frame.aovs.begin(), frame.aovs.end(), render::Aov::Depth);
    if (it != frame.aovs.end()) {
      const std::size_t c = static_cast<std::size_t>(it - frame.aovs.begin());
      depth = [&frame, c](int x, int y) { return double(frame.aov(x, y, c)); };
    }
    (void)report::draw_edge_labels(frame.width, frame.height, frame.rgb, settings.camera, scene.labels, &frame.alpha,
                                   depth, line_style(scene).depth_tolerance);
  }
  const std::vector<render::Aov> asked = o.aov_list.empty() ? std::vector<render::Aov>{} : parse_aovs(o.aov_list);
  if (std::find(asked.begin(), asked.end(), render::Aov::Depth) == asked.end()) frame.drop_aov(render::Aov::Depth);
  if (o.analysis.legend &&
      !report::draw_legends(frame.width, frame.height, frame.rgb,
                            report::scene_legends(scene, settings.analysis, frame.analysis_range), &frame.alpha))
    warnings.push_back("--legend: not every legend drawn (the image is under " +
                       std::to_string(report::kLegendMinWidth) + "x" + std::to_string(report::kLegendMinHeight) +
                       " or too small for them)");
  return warnings;
}

}  // namespace cs::scene
