#pragma once
// The curvature and draft maps as the user asks for them (--mode curvature|draft and the
// Analysis options), as given: validated when used.
#include <string>
#include <utility>

#include <cs/core/analysis.h>

namespace cs::scene {

struct AnalysisRequest {
  std::string curvature = "mean";  // the quantity a curvature map shows
  std::string pull;                // "x,y,z"; empty: the view's up
  double draft_angle = 3.0;        // degrees
  std::string range;               // "lo,hi"; empty: automatic
  std::string percentiles = "2,98";
  bool legend = false;  // the map's key drawn into the image

  // The analysis that --mode `mode` asks for (none unless it is curvature or draft); throws
  // std::invalid_argument naming the option.
  [[nodiscard]] core::AnalysisParams params(const std::string& mode) const;
};

// One line for the user about a curvature map's colours: the quantity, its range and
// units, and where the range came from.
[[nodiscard]] std::string range_note(const core::AnalysisParams& p, std::pair<double, double> range);

// True for the modes that draw a map instead of a shading: curvature, draft.
[[nodiscard]] bool is_analysis_mode(const std::string& mode);

}  // namespace cs::scene
