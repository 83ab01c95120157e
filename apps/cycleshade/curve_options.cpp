#include "curve_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include <cs/core/colour_map.h>

#include "cli_values.h"

namespace cs::app {

void CurveOptions::add_to(CLI::App& cmd) {
  cmd.add_option("--curve-width", width, "Width of the drawn field lines, pixels")->capture_default_str();
  cmd.add_option("--halo", halo, "Depth-aware halos this many pixels wide around field lines (0: none)")
      ->capture_default_str();
  cmd.add_option("--halo-gap", halo_gap, "Halos hide lines this far behind (world units; default 2% of the scene)");
  cmd.add_option("--colour-by", colour_by, "Colour field lines by: none | speed | time")->capture_default_str();
  cmd.add_option("--colour-map", colour_map, "Colour map: " + join(core::ColourMap::names()))->capture_default_str();
  cmd.add_option("--colour-range", colour_range, "lo,hi the colour map spans (default: the lines' range)");
}

void CurveOptions::apply(render::RenderSettings& s) const {
  s.curve_width_px = width;
  s.curve_halo_px = halo;
  s.curve_halo_gap = halo_gap;
}

std::vector<std::vector<core::Rgb>> CurveOptions::colours(const std::vector<flow::FieldLine>& lines,
                                                          const flow::VectorField* field) const {
  if (colour_by == "none") return {};
  if (colour_by != "speed" && colour_by != "time")
    throw std::invalid_argument("--colour-by: expected none, speed or time, got '" + colour_by + "'");
  const auto map = core::ColourMap::named(colour_map);
  if (!map) throw std::invalid_argument("--colour-map: expected " + join(core::ColourMap::names()) + ", got '" + colour_map + "'");
  std::vector<std::vector<double>> values;
  double lo = INFINITY, hi = -INFINITY;
  for (const flow::FieldLine& l : lines) {
    auto& v = values.emplace_back();
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      double x = l.times.size() == l.points.size() ? l.times[i] : 0.0;
      if (colour_by == "speed" && l.speeds.size() == l.points.size()) {
        x = l.speeds[i];
      } else if (colour_by == "speed") {
        const auto u = field ? field->at(l.points[i], x) : std::nullopt;
        // The last point can sit on the boundary or a masked face: its neighbour's speed.
        x = u ? glm::length(*u) : (v.empty() ? 0.0 : v.back());
      }
      v.push_back(x);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  if (!std::isfinite(lo)) return {};  // no points: nothing to colour
  if (!colour_range.empty()) {
    std::tie(lo, hi) = parse_pair("--colour-range", colour_range);
    if (!(hi > lo)) throw std::invalid_argument("--colour-range: expected lo,hi with lo < hi, got '" + colour_range + "'");
  }
  if (!(hi > lo)) hi = lo + 1;  // a constant: the lowest colour
  std::fprintf(stderr, "cycleshade: note: %s %s from %s (map's start) to %s (end)\n", colour_map.c_str(), colour_by.c_str(),
               format_number(lo).c_str(), format_number(hi).c_str());
  std::vector<std::vector<core::Rgb>> out;
  for (const auto& v : values) {
    auto& c = out.emplace_back();
    for (double x : v) c.push_back(map->at((x - lo) / (hi - lo)));
  }
  return out;
}

}  // namespace cs::app
