#include "cs/scene/curve_request.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <glm/geometric.hpp>

#include <cs/core/colour_map.h>

#include "cs/scene/values.h"

namespace cs::scene {

void CurveRequest::apply(render::RenderSettings& s) const {
  check_number("--curve-width", width, inclusive(0.5, 100, "pixels"), "curve width");
  check_number("--halo", halo, inclusive(0, 50, "pixels"), "curve halo width", " (0: none)");
  // "0 or positive": at least 0, as the help's default says.
  if (!(halo_gap >= 0 && std::isfinite(halo_gap)))
    throw std::invalid_argument("--halo-gap: curve halo gap must be 0 or positive, in world units (0: 2% of the "
                                "scene), got " + exact_number(halo_gap));
  s.curve_width_px = width;
  s.curve_halo_px = halo;
  s.curve_halo_gap = halo_gap;
}

std::vector<std::vector<core::Rgb>> CurveRequest::colours(const std::vector<flow::FieldLine>& lines,
                                                          const flow::VectorField* field, Reporter& reporter,
                                                          std::optional<geom::Scene::CurveColourKey>* key) const {
  if (colour_by == "none") return {};
  if (colour_by != "speed" && colour_by != "time")
    throw std::invalid_argument("--colour-by: expected none, speed or time, got '" + colour_by + "'");
  const auto map = core::ColourMap::named(colour_map);
  if (!map) throw std::invalid_argument("--colour-map: expected " + join(core::ColourMap::names()) + ", got '" + colour_map + "'");
  std::vector<std::vector<double>> values;
  std::vector<double> all;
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
      if (std::isfinite(x)) all.push_back(x);
    }
  }
  if (all.empty()) return {};  // no points: nothing to colour
  // The 2nd to the 98th percentile of the points' values: lines that stall near a wall or
  // at a stagnation point would otherwise pull the range down to nothing (a 6e-11 start
  // on the motorbike), and one fast point up.
  const auto percentile = [&](double q) {
    const auto k = static_cast<std::ptrdiff_t>(std::lround(q * static_cast<double>(all.size() - 1)));
    std::nth_element(all.begin(), all.begin() + k, all.end());
    return all[static_cast<std::size_t>(k)];
  };
  double lo = percentile(0.02), hi = percentile(0.98);
  std::string where = " (the 2nd percentile of its points, the map's start) to " + format_number(hi) +
                      " (the 98th, its end; --colour-range sets them)";
  if (!colour_range.empty()) {
    std::tie(lo, hi) = parse_pair("--colour-range", colour_range);
    if (!(hi > lo)) throw std::invalid_argument("--colour-range: expected lo,hi with lo < hi, got '" + colour_range + "'");
    where = " (map's start) to " + format_number(hi) + " (end)";
  }
  if (!(hi > lo)) hi = lo + 1;  // a constant: the lowest colour
  reporter.message(Level::Note, colour_map + " " + colour_by + " from " + format_number(lo) + where);
  if (key) {
    const bool speed = colour_by == "speed";
    // Time: the integration time of field lines; on a surface, the step count times its step.
    *key = geom::Scene::CurveColourKey{colour_by, speed ? "|v|, the field's units" : "integration time", colour_map, lo,
                                       hi};
  }
  std::vector<std::vector<core::Rgb>> out;
  for (const auto& v : values) {
    auto& c = out.emplace_back();
    for (double x : v) c.push_back(map->at((x - lo) / (hi - lo)));
  }
  return out;
}

}  // namespace cs::scene
