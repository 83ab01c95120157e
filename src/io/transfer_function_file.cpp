#include "cs/io/transfer_function_file.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include "cs/io/grid_data.h"
#include "cs/io/io_error.h"

namespace cs::io {
namespace {

using nlohmann::json;

double number(const json& j, const std::string& what) {
  if (!j.is_number()) throw std::runtime_error(what + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw std::runtime_error(what + " must be finite");
  return v;
}

geom::TransferFunction ours(const json& doc, double lo, double hi) {
  std::vector<geom::TransferPoint> points;
  for (const json& p : doc.at("points")) {
    if (!p.is_object()) throw std::runtime_error("each point must be an object");
    for (const auto& [key, value] : p.items())
      if (key != "at" && key != "rgb" && key != "opacity") throw std::runtime_error("unknown key '" + key + "' in a point");
    geom::TransferPoint t;
    t.at = number(p.at("at"), "\"at\"");
    const json& rgb = p.at("rgb");
    if (!rgb.is_array() || rgb.size() != 3) throw std::runtime_error("\"rgb\" must be three numbers");
    for (int c = 0; c < 3; ++c) t.rgb[c] = number(rgb[static_cast<std::size_t>(c)], "\"rgb\"");
    t.opacity = number(p.at("opacity"), "\"opacity\"");
    points.push_back(t);
  }
  return geom::TransferFunction(std::move(points), lo, hi);
}

geom::TransferFunction paraview(const json& map) {
  const json& rgb = map.at("RGBPoints");
  if (!rgb.is_array() || rgb.size() < 8 || rgb.size() % 4 != 0)
    throw std::runtime_error("\"RGBPoints\" must hold x, r, g, b for at least two points");
  std::map<double, core::Rgb> colours;
  for (std::size_t i = 0; i < rgb.size(); i += 4)
    colours[number(rgb[i], "RGBPoints")] = {number(rgb[i + 1], "RGBPoints"), number(rgb[i + 2], "RGBPoints"),
                                            number(rgb[i + 3], "RGBPoints")};
  std::map<double, double> opacity;
  if (map.contains("Points")) {
    const json& pts = map.at("Points");
    if (!pts.is_array() || pts.size() % 4 != 0) throw std::runtime_error("\"Points\" must hold x, opacity, midpoint, sharpness");
    for (std::size_t i = 0; i < pts.size(); i += 4) opacity[number(pts[i], "Points")] = number(pts[i + 1], "Points");
  }
  const double lo = colours.begin()->first, hi = colours.rbegin()->first;
  if (!(hi > lo)) throw std::runtime_error("\"RGBPoints\" span no range");
  const auto opacity_at = [&](double x) {
    if (opacity.empty()) return 0.3 * (x - lo) / (hi - lo);
    if (x <= opacity.begin()->first) return opacity.begin()->second;
    if (x >= opacity.rbegin()->first) return opacity.rbegin()->second;
    const auto b = opacity.upper_bound(x), a = std::prev(b);
    return a->second + (b->second - a->second) * (x - a->first) / (b->first - a->first);
  };
  // One point at every colour and opacity position, colour interpolated where only the
  // opacity has one.
  std::map<double, int> xs;
  for (const auto& [x, c] : colours) xs[x];
  for (const auto& [x, o] : opacity)
    if (x > lo && x < hi) xs[x];
  std::vector<geom::TransferPoint> points;
  for (const auto& [x, unused] : xs) {
    const auto b = colours.lower_bound(x);
    core::Rgb c = b->second;
    if (b->first != x) {
      const auto a = std::prev(b);
      c = a->second + (b->second - a->second) * ((x - a->first) / (b->first - a->first));
    }
    points.push_back({(x - lo) / (hi - lo), glm::clamp(c, core::Rgb{0}, core::Rgb{1}), std::clamp(opacity_at(x), 0.0, 1.0)});
  }
  return geom::TransferFunction(std::move(points), lo, hi);
}

}  // namespace

geom::TransferFunction read_transfer_function(const std::filesystem::path& file, double lo, double hi) {
  const std::string text = read_file_bytes(file);
  try {
    const json doc = json::parse(text);
    if (doc.is_object() && doc.contains("points")) return ours(doc, lo, hi);
    if (doc.is_array() && !doc.empty() && doc[0].is_object() && doc[0].contains("RGBPoints")) return paraview(doc[0]);
    if (doc.is_object() && doc.contains("RGBPoints")) return paraview(doc);
    throw std::runtime_error("is neither {\"points\": [...]} nor a ParaView colour map (\"RGBPoints\")");
  } catch (const json::exception& e) {
    throw IoError(file, std::string("is not a transfer function: ") + e.what());
  } catch (const std::exception& e) {
    throw IoError(file, e.what());
  }
}

}  // namespace cs::io
