#include "cs/report/analysis_legend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cs/report/canvas.h"

namespace cs::report {
namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

std::string degrees_text(double radians) { return number(core::degrees(radians)) + " deg"; }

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

Ink ink(const core::Rgb& c) { return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)}; }

constexpr Ink kPanel{0.08f, 0.08f, 0.1f}, kText{0.95f, 0.95f, 0.95f};
constexpr int kMargin = 10, kPad = 8, kBar = 14;

}  // namespace

bool draw_analysis_legend(int width, int height, std::vector<float>& rgb, const core::AnalysisParams& p,
                          const std::optional<std::pair<double, double>>& range, std::vector<float>* alpha) {
  if (width < kLegendMinWidth || height < kLegendMinHeight || p.kind == core::AnalysisKind::None) return false;
  Canvas c(width, height, rgb);
  const auto opaque = [&](int x0, int y0, int x1, int y1) {  // the panel, inclusive, clipped to the image
    if (!alpha || alpha->size() != static_cast<std::size_t>(width) * height) return;
    for (int y = std::max(y0, 0); y <= std::min(y1, height - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, width - 1); ++x) (*alpha)[static_cast<std::size_t>(y) * width + x] = 1;
  };
  const int line = Canvas::text_height() + 4;
  if (p.kind == core::AnalysisKind::Draft) {
    const std::pair<core::DraftClass, std::string> rows[] = {
        {core::DraftClass::Positive, "positive >= " + degrees_text(p.draft_angle)},
        {core::DraftClass::InBetween, "in between"},
        {core::DraftClass::Vertical, "vertical (0 deg)"},
        {core::DraftClass::Negative, "negative <= " + degrees_text(-p.draft_angle)},
    };
    const std::string heading = "draft against the pull";
    int text_w = c.text_width(heading);
    for (const auto& [cls, label] : rows) text_w = std::max(text_w, kBar + 6 + c.text_width(label));
    const int x1 = width - kMargin, x0 = x1 - text_w - 2 * kPad, y0 = kMargin;
    const int y1 = y0 + 2 * kPad + line * 5;
    c.rect(x0, y0, x1, y1, kPanel, 0.75f);
    opaque(x0, y0, x1, y1);
    c.text(x0 + kPad, y0 + kPad, heading, kText);
    int y = y0 + kPad + line;
    for (const auto& [cls, label] : rows) {
      c.rect(x0 + kPad, y + 1, x0 + kPad + kBar - 1, y + kBar - 1, ink(core::draft_colour(cls)));
      c.text(x0 + kPad + kBar + 6, y, label, kText);
      y += line;
    }
    return true;
  }
  if (!range) return false;
  // The bar: the colour map from the range's top (hi) down to its bottom (lo), labelled at
  // both ends and, for signed quantities, at 0 where it lies inside.
  const auto [lo, hi] = *range;
  const int bar_h = std::clamp(height / 3, 60, 240);
  const auto [name, units] = title(p);
  const std::string top = number(hi), bottom = number(lo);
  const int label_w = std::max(c.text_width(top), c.text_width(bottom));
  const int panel_w = std::max({c.text_width(name), c.text_width(units), kBar + 6 + label_w}) + 2 * kPad;
  const int x1 = width - kMargin, x0 = x1 - panel_w, y0 = kMargin;
  const int bar_x0 = x0 + kPad, bar_y0 = y0 + kPad + 2 * line;
  c.rect(x0, y0, x1, bar_y0 + bar_h + kPad, kPanel, 0.75f);
  opaque(x0, y0, x1, bar_y0 + bar_h + kPad);
  c.text(x0 + kPad, y0 + kPad, name, kText);
  c.text(x0 + kPad, y0 + kPad + line, units, kText);
  for (int j = 0; j < bar_h; ++j) {
    const double value = hi - (hi - lo) * (j + 0.5) / bar_h;
    c.hline(bar_x0, bar_x0 + kBar - 1, bar_y0 + j, ink(core::analysis_colour(value, *range, p)));
  }
  const auto tick = [&](double value, const std::string& label) {
    const int y = bar_y0 + static_cast<int>(std::lround((hi - value) / (hi - lo) * (bar_h - 1)));
    c.hline(bar_x0 + kBar, bar_x0 + kBar + 3, y, kText);
    c.text(bar_x0 + kBar + 6, std::clamp(y - Canvas::text_height() / 2, bar_y0 - 2, bar_y0 + bar_h - Canvas::text_height()),
           label, kText);
  };
  tick(hi, top);
  tick(lo, bottom);
  if (core::is_signed(p.quantity) && lo < 0 && hi > 0 && std::abs(lo) > 0.15 * (hi - lo) && hi > 0.15 * (hi - lo))
    tick(0.0, "0");
  return true;
}

}  // namespace cs::report
