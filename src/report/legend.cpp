#include "cs/report/legend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cs/core/colour_map.h>

#include "cs/report/analysis_legend.h"
#include "cs/report/canvas.h"

namespace cs::report {
namespace {

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

// The lines of `text` (none for an empty one).
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

Ink ink(const core::Rgb& c) { return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)}; }

constexpr Ink kPanel{0.08f, 0.08f, 0.1f}, kText{0.95f, 0.95f, 0.95f};
constexpr int kMargin = 10, kPad = 8, kBar = 14, kGap = 8;
constexpr int kLine = Canvas::text_height() + 4;

// Draws one legend with its panel's top at y0 and right edge at x1; returns the panel's
// bottom row, or -1 (nothing drawn) if it would reach below `bottom`.
struct Drawer {
  Canvas& c;
  int x1, bottom;
  std::vector<float>* alpha;

  void panel(int x0, int y0, int y1) const {
    c.rect(x0, y0, x1, y1, kPanel, 0.75f);
    if (!alpha || alpha->size() != static_cast<std::size_t>(c.width()) * c.height()) return;
    for (int y = std::max(y0, 0); y <= std::min(y1, c.height() - 1); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x1, c.width() - 1); ++x)
        (*alpha)[static_cast<std::size_t>(y) * c.width() + x] = 1;
  }

  int operator()(int y0, const Key& k) const {
    int text_w = c.text_width(k.heading);
    for (const auto& [label, colour] : k.rows) text_w = std::max(text_w, kBar + 6 + c.text_width(label));
    const int x0 = x1 - text_w - 2 * kPad;
    const int y1 = y0 + 2 * kPad + kLine * (1 + static_cast<int>(k.rows.size()));
    if (y1 > bottom) return -1;
    panel(x0, y0, y1);
    c.text(x0 + kPad, y0 + kPad, k.heading, kText);
    int y = y0 + kPad + kLine;
    for (const auto& [label, colour] : k.rows) {
      c.rect(x0 + kPad, y + 1, x0 + kPad + kBar - 1, y + kBar - 1, ink(colour));
      c.text(x0 + kPad + kBar + 6, y, label, kText);
      y += kLine;
    }
    return y1;
  }

  // The bar: the colours from the top (hi) down to the bottom (lo), labelled at both ends
  // and at 0 where it lies well inside.
  int operator()(int y0, const ColourBar& b) const {
    const double lo = b.lo, hi = b.hi;
    const int bar_h = std::clamp(c.height() / 3, 60, 240);
    const std::string top = number(hi), low = number(lo);
    const int label_w = std::max(c.text_width(top), c.text_width(low));
    const std::vector<std::string> note = lines(b.note);
    int panel_w = std::max({c.text_width(b.title), c.text_width(b.units), kBar + 6 + label_w});
    for (const std::string& l : note) panel_w = std::max(panel_w, c.text_width(l));
    panel_w += 2 * kPad;
    const int x0 = x1 - panel_w;
    const int bar_x0 = x0 + kPad, bar_y0 = y0 + kPad + 2 * kLine;
    const int y1 = bar_y0 + bar_h + kPad + kLine * static_cast<int>(note.size());
    if (y1 > bottom) return -1;
    panel(x0, y0, y1);
    c.text(x0 + kPad, y0 + kPad, b.title, kText);
    c.text(x0 + kPad, y0 + kPad + kLine, b.units, kText);
    for (int j = 0; j < bar_h; ++j) c.hline(bar_x0, bar_x0 + kBar - 1, bar_y0 + j, ink(b.colour(hi - (hi - lo) * (j + 0.5) / bar_h)));
    const auto tick = [&](double value, const std::string& label) {
      const int y = bar_y0 + static_cast<int>(std::lround((hi - value) / (hi - lo) * (bar_h - 1)));
      c.hline(bar_x0 + kBar, bar_x0 + kBar + 3, y, kText);
      c.text(bar_x0 + kBar + 6,
             std::clamp(y - Canvas::text_height() / 2, bar_y0 - 2, bar_y0 + bar_h - Canvas::text_height()), label, kText);
    };
    tick(hi, top);
    tick(lo, low);
    if (b.zero_tick && lo < 0 && hi > 0 && std::abs(lo) > 0.15 * (hi - lo) && hi > 0.15 * (hi - lo)) tick(0.0, "0");
    for (std::size_t i = 0; i < note.size(); ++i)
      c.text(x0 + kPad, bar_y0 + bar_h + kPad + kLine * static_cast<int>(i), note[i], kText);
    return y1;
  }
};

}  // namespace

bool draw_legends(int width, int height, std::vector<float>& rgb, const std::vector<Legend>& legends,
                  std::vector<float>* alpha) {
  if (width < kLegendMinWidth || height < kLegendMinHeight || legends.empty()) return false;
  Canvas c(width, height, rgb);
  const Drawer draw{c, width - kMargin, height - kMargin, alpha};
  int y = kMargin;
  bool all = true;
  for (const Legend& l : legends) {  // one that does not fit is left out; a smaller next one may
    const int bottom = std::visit([&](const auto& legend) { return draw(y, legend); }, l);
    if (bottom < 0) {
      all = false;
      continue;
    }
    y = bottom + kGap;
  }
  return all;
}

std::vector<Legend> scene_legends(const geom::Scene& scene, const core::AnalysisParams& analysis,
                                  const std::optional<std::pair<double, double>>& range) {
  std::vector<Legend> out;
  if (auto a = analysis_legend(analysis, range)) out.push_back(std::move(*a));
  if (scene.curve_key) {
    const geom::Scene::CurveColourKey& k = *scene.curve_key;
    const auto map = core::ColourMap::named(k.colour_map);
    // The lines are shaded (Eq. 7): their brightness is the stripes, their hue the value.
    if (map && k.hi > k.lo)
      out.emplace_back(ColourBar{k.quantity, k.units, k.lo, k.hi,
                                 [map = *map, lo = k.lo, hi = k.hi](double v) { return map.at((v - lo) / (hi - lo)); },
                                 false, "hue: the value\nbrightness: shading"});
  }
  if (!scene.line_key.empty()) out.emplace_back(Key{"edges by continuity", scene.line_key});
  return out;
}

std::string legend_problem(const geom::Scene& scene, const core::AnalysisParams& analysis) {
  if (analysis.kind != core::AnalysisKind::None || scene.curve_key || !scene.line_key.empty()) return {};
  return "--legend: there is nothing to explain: it goes with --mode curvature or draft, --colour-by speed or "
         "time, or --edges continuity";
}

}  // namespace cs::report
