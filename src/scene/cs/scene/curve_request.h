#pragma once
// How `render --field` draws its field lines: width, halos, colour by a scalar.
#include <optional>
#include <string>
#include <vector>

#include <cs/flow/integrate.h>
#include <cs/geom/scene.h>
#include <cs/render/render_settings.h>

#include "cs/scene/reporter.h"

namespace cs::scene {

struct CurveRequest {
  double width = 2.0;
  double halo = 0, halo_gap = 0;
  std::string colour_by = "none", colour_map = "viridis", colour_range;

  void apply(render::RenderSettings& s) const;
  // One colour per point of each line (empty when not colouring), from its speed (the
  // line's own speeds where it has them, else `field`'s, which may then not be null) or its
  // time. A note to `reporter` says the range the map spans; `key` (if given) gets it too,
  // for a legend.
  [[nodiscard]] std::vector<std::vector<core::Rgb>> colours(
      const std::vector<flow::FieldLine>& lines, const flow::VectorField* field, Reporter& reporter,
      std::optional<geom::Scene::CurveColourKey>* key = nullptr) const;
};

}  // namespace cs::scene
