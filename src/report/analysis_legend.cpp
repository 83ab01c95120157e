#include "cs/report/analysis_legend.h"

#include <cstdio>
#include <string>

namespace cs::report {
namespace {

std::string degrees_text(double radians) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g deg", core::degrees(radians));
  return s;
}

// The quantity and its units, as two lines of the heading.
std::pair<std::string, std::string> title(const core::AnalysisParams& p) {
  using Q = core::CurvatureQuantity;
  switch (p.quantity) {
    case Q::K1: return {"k1", "1/length"};
    case Q::K2: return {"k2", "1/length"};
    case Q::Mean: return {"mean curvature", "1/length"};
    case Q::Gauss: return {"Gaussian curv.", "1/length^2"};
    case Q::Radius: return {"smallest radius", "length"};
    case Q::ShapeIndex: return {"shape index", "cup -1, cap +1"};
    case Q::Curvedness: return {"curvedness", "1/length"};
  }
  return {};
}

}  // namespace

std::optional<Legend> analysis_legend(const core::AnalysisParams& p, const std::optional<std::pair<double, double>>& range) {
  if (p.kind == core::AnalysisKind::Draft)
    return Key{"draft against the pull",
               {{"positive >= " + degrees_text(p.draft_angle), core::draft_colour(core::DraftClass::Positive)},
                {"in between", core::draft_colour(core::DraftClass::InBetween)},
                {"vertical (0 deg)", core::draft_colour(core::DraftClass::Vertical)},
                {"negative <= " + degrees_text(-p.draft_angle), core::draft_colour(core::DraftClass::Negative)}}};
  if (p.kind != core::AnalysisKind::Curvature || !range) return std::nullopt;
  auto [name, units] = title(p);
  return ColourBar{std::move(name), std::move(units), range->first, range->second,
                   [p, r = *range](double v) { return core::analysis_colour(v, r, p); }, core::is_signed(p.quantity), ""};
}

}  // namespace cs::report
