#include "cs/render/mapping_plot.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include <cs/core/mapping_table.h>

namespace cs::render {
namespace {

using core::Rgb;

struct Canvas {
  PlotImage& img;
  void set(int x, int y, const Rgb& c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    float* p = &img.rgb[3 * (static_cast<std::size_t>(y) * img.width + x)];
    p[0] = static_cast<float>(c.r), p[1] = static_cast<float>(c.g), p[2] = static_cast<float>(c.b);
  }
  // A vertical span between two rows, so steep curves stay connected.
  void span(int x, int y0, int y1, const Rgb& c) {
    if (y0 > y1) std::swap(y0, y1);
    for (int y = y0; y <= y1; ++y) set(x, y, c);
  }
};

// One curve panel: rows [top, top + h), value range [0, vmax], grid every 30 degrees.
void curve_panel(Canvas& cv, int top, int h, const core::MappingFunction& g) {
  const int w = cv.img.width;
  std::vector<core::MappingValue> values(static_cast<std::size_t>(w));
  double vmax = 1.0;
  for (int x = 0; x < w; ++x) {
    values[x] = core::evaluate(g, core::kPi * x / (w - 1));
    vmax = std::max({vmax, values[x].sum, values[x].rgb.r, values[x].rgb.g, values[x].rgb.b});
  }
  const auto row = [&](double v) { return top + h - 1 - static_cast<int>(std::lround(v / vmax * (h - 1))); };
  for (int deg = 0; deg <= 180; deg += 30)
    cv.span(static_cast<int>(std::lround(deg / 180.0 * (w - 1))), top, top + h - 1, Rgb{0.85});
  for (int x = 0; x < w; ++x) cv.set(x, row(0), Rgb{0.6});
  const bool coloured = !g.colours.empty();
  for (int x = 1; x < w; ++x) {
    if (coloured)
      for (int ch = 0; ch < 3; ++ch) {
        Rgb c{0.0};
        c[ch] = 0.9;
        cv.span(x, row(values[x - 1].rgb[ch]), row(values[x].rgb[ch]), c);
      }
    cv.span(x, row(values[x - 1].sum), row(values[x].sum), Rgb{0.0});
  }
}

}  // namespace

PlotImage plot_mapping_functions(const core::ShadingParams& params, int width, int height) {
  PlotImage img{std::max(width, 64), std::max(height, 96), {}};
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 1.0f);
  Canvas cv{img};
  const int panel = img.height / 3;
  const int gap = std::max(2, panel / 20);
  curve_panel(cv, 0, panel - gap, params.cycle.g);
  curve_panel(cv, panel, panel - gap, params.hatch.g);
  const core::MappingTable2D table(params.cycle.g, img.width, 16);
  const int table_top = 2 * panel;
  const int table_h = img.height - table_top;
  for (int y = 0; y < table_h; ++y) {
    const double lambda = table.max_lambda() * y / std::max(table_h - 1, 1);
    for (int x = 0; x < img.width; ++x) {
      const core::MappingValue v = table.lookup(core::kPi * x / (img.width - 1), lambda);
      cv.set(x, table_top + y, glm::clamp(v.rgb, Rgb{0.0}, Rgb{1.0}));
    }
  }
  return img;
}

}  // namespace cs::render
