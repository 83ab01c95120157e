#include "cs/core/presets.h"

#include <stdexcept>

namespace cs::core {

std::vector<Rgb> paper_cycle_colours() {
  // Rec. 709 luminance 0.52, 0.49, 0.54.
  return {Rgb{0.2, 0.65, 0.2}, Rgb{0.3, 0.5, 1.0}, Rgb{1.0, 0.45, 0.1}};
}

namespace {

MappingFunction gaussians(double spacing_deg, double width_deg) {
  MappingFunction g;
  g.profile = {ProfileKind::Gauss, radians(width_deg)};
  g.spacing = radians(spacing_deg);
  return g;
}

ShadingParams base_params() {
  ShadingParams p;
  p.pattern = Pattern::Cycle;
  p.base = Base::Phong;
  p.cycle.g = gaussians(8, 1.0);
  p.hatch.g = gaussians(15, 2.0);
  return p;
}

ShadingParams make(const std::string& name) {
  ShadingParams p = base_params();
  if (name == "phong") {
    p.pattern = Pattern::None;
    p.highlights = true;
  } else if (name == "fig8a") {
    p.base = Base::None;
    p.cycle.g = gaussians(10, 2.5);
    p.cycle.g.colours = paper_cycle_colours();
    p.cycle.strength = 1.0;
  } else if (name == "fig8b") {
    p.cycle.g = gaussians(10, 2.5);
    p.cycle.g.colours = paper_cycle_colours();
  } else if (name == "fig8c") {
    p.cycle.g = gaussians(10, 2.0);
  } else if (name == "fig8d") {
    p.base = Base::CoolWarm;
    p.highlights = true;
    p.cycle.strength = 0.45;
  } else if (name == "assessment") {
    // Hard-edged black and white maxima with grey between them, in both directions.
    p.pattern = Pattern::Hatched;
    p.base = Base::None;
    p.cycle.strength = 1.0;
    p.cycle.g.profile = {ProfileKind::Box, radians(2.0)};
    p.cycle.g.spacing = radians(10);
    p.cycle.g.colours = {Rgb{1.0}, Rgb{0.0}};
    p.cycle.g.gap = Rgb{0.5};
    p.hatch.g.profile = {ProfileKind::Box, radians(1.5)};
    p.hatch.g.spacing = radians(15);
    p.hatch.g.colours = {Rgb{0.85}, Rgb{0.15}};
    p.hatch.g.gap = Rgb{0.5};
    p.hatch.combine = HatchCombine::Add;
    p.hatch.strength = 1.0;
  } else if (name == "kinks") {
    p.cycle.g.profile = {ProfileKind::Ramp, radians(5.0)};
    p.cycle.g.spacing = radians(10);
    p.cycle.strength = 0.7;
  } else if (name == "visualization") {
    p.cycle.g = gaussians(30, 6.0);
    p.cycle.strength = 0.3;
  } else if (name == "hatched") {
    // Wide, slightly overlapping coloured maxima (almost isoluminant) carry the cycles;
    // narrow luminance hatching runs across them.
    p.pattern = Pattern::Hatched;
    p.phong.ka = 0.15;
    p.phong.kd = 0.3;
    p.cycle.strength = 0.9;
    p.cycle.g = gaussians(10, 3.5);
    p.cycle.g.colours = paper_cycle_colours();
    p.hatch.g = gaussians(12, 1.5);
    p.hatch.strength = 0.8;
  } else if (name == "zebra") {
    // Classic reflection lines: black and white tubes of equal width, nothing else.
    p.pattern = Pattern::Zebra;
    p.base = Base::None;
    p.cycle.strength = 1.0;
    p.cycle.lambert_weight = 0.0;
    p.cycle.g.profile = {ProfileKind::Box, radians(2.5)};  // half of the spacing: equal stripes
    p.cycle.g.spacing = radians(10);
  } else if (name == "inspect") {
    // Needs no tuning: two families of peaked stripes (hat profiles), bright on black and
    // everywhere alike (no Lambert fade), 2 degrees apart so that the anti-aliasing
    // hierarchy shows each pixel the densest level it resolves. Each pixel's grey follows
    // its angles linearly, so a small tilt of the normal changes it wherever it lies
    // (bench/inspect_detection.py: docs/analysis.md).
    p.pattern = Pattern::Hatched;
    p.base = Base::None;
    p.cycle.strength = 1.0;
    p.cycle.lambert_weight = 0.0;
    p.cycle.g.profile = {ProfileKind::Hat, radians(1.0)};
    p.cycle.g.spacing = radians(2);
    p.hatch.g.profile = {ProfileKind::Hat, radians(1.0)};
    p.hatch.g.spacing = radians(2);
    p.hatch.strength = 1.0;
  } else if (name != "default") {
    throw std::invalid_argument(name);
  }
  return p;
}

}  // namespace

std::vector<std::string> preset_names() {
  return {"default", "phong", "fig8a", "fig8b", "fig8c", "fig8d",
          "assessment", "kinks", "visualization", "hatched", "zebra", "inspect"};
}

std::optional<ShadingParams> preset(const std::string& name) {
  for (const auto& n : preset_names())
    if (n == name) return make(name);
  return std::nullopt;
}

}  // namespace cs::core
