#include "cs/scene/analysis_request.h"

#include <stdexcept>
#include <tuple>

#include "cs/scene/values.h"

namespace cs::scene {

bool is_analysis_mode(const std::string& mode) { return mode == "curvature" || mode == "draft"; }

core::AnalysisParams AnalysisRequest::params(const std::string& mode) const {
  core::AnalysisParams p;
  if (mode == "curvature") p.kind = core::AnalysisKind::Curvature;
  if (mode == "draft") p.kind = core::AnalysisKind::Draft;
  const auto q = core::curvature_quantity_from_string(curvature);
  if (!q)
    throw std::invalid_argument("--curvature: unknown quantity '" + curvature + "' (" +
                                join(core::curvature_quantity_names()) + ")");
  p.quantity = *q;
  if (!pull.empty()) p.pull = parse_vec3("--pull", pull);
  p.draft_angle = core::radians(draft_angle);
  if (!range.empty()) p.range = parse_pair("--range", range);
  std::tie(p.percentile_lo, p.percentile_hi) = parse_pair("--percentiles", percentiles);
  if (auto e = core::validate(p); !e.empty()) {
    // The value as given, after core's reason.
    const std::string given = e.starts_with("--pull")          ? pull
                              : e.starts_with("--draft-angle") ? exact_number(draft_angle)
                              : e.starts_with("--range")       ? range
                                                               : percentiles;
    throw std::invalid_argument(e + ", got " + given);
  }
  return p;
}

std::string range_note(const core::AnalysisParams& p, std::pair<double, double> range) {
  const bool is_radius = p.quantity == core::CurvatureQuantity::Radius;
  const char* units = p.quantity == core::CurvatureQuantity::ShapeIndex ? ""
                      : is_radius                                       ? " model units"
                      : p.quantity == core::CurvatureQuantity::Gauss    ? " 1/model units^2"
                                                                        : " 1/model units";
  std::string how = p.range ? "as given by --range"
                    : p.quantity == core::CurvatureQuantity::ShapeIndex
                        ? "the whole scale (cup -1, saddle 0, cap +1)"
                        : "percentiles " + format_number(p.percentile_lo) + " to " + format_number(p.percentile_hi) +
                              " of the image" + (core::is_signed(p.quantity) ? ", symmetric about 0" : "");
  return "curvature " + core::to_string(p.quantity) + ": colours from " + format_number(range.first) + " (" +
         (core::is_signed(p.quantity) ? "blue" : "purple") + ") to " + format_number(range.second) + " (" +
         (core::is_signed(p.quantity) ? "red" : "yellow") + ")" + units + " (" + how + ")";
}

}  // namespace cs::scene
