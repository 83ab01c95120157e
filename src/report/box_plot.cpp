#include "cs/report/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cs/report/canvas.h"

namespace cs::report {
namespace {

using Rgb = Ink;

// Box colours per imperfection (Okabe-Ito: told apart with any colour vision).
const Rgb kColours[] = {{0.0f, 0.45f, 0.70f}, {0.90f, 0.62f, 0.0f}, {0.0f, 0.62f, 0.45f}, {0.80f, 0.47f, 0.65f},
                        {0.34f, 0.71f, 0.91f}, {0.84f, 0.37f, 0.0f}};

}  // namespace

BoxPlotImage draw_box_plot(const study::StudyAnalysis& a, int width, int height) {
  BoxPlotImage image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height * 3, 1.0f)};
  Canvas c(width, height, image.rgb);
  const Rgb ink{0.1f, 0.1f, 0.1f}, grid{0.85f, 0.85f, 0.85f};
  double longest = 1;
  for (const auto& s : a.by_cell)
    for (const double t : s.times_s) longest = std::max(longest, t);
  const double step = longest > 20 ? 5 : longest > 8 ? 2 : 1;
  const double top_s = std::ceil(longest / step) * step;
  const int left = 56, right = width - 16, top = 34, bottom = height - 52;
  const auto y_of = [&](double s) { return bottom - static_cast<int>(std::lround((bottom - top) * s / top_s)); };

  c.text(left, 10, "correct answers' times (s) per shading and imperfection", ink);
  for (double s = 0; s <= top_s + 1e-9; s += step) {
    c.hline(left, right, y_of(s), grid);
    char label[16];
    std::snprintf(label, sizeof label, "%g", s);
    c.text(left - 8 - c.text_width(label), y_of(s) - 6, label, ink);
  }
  c.vline(left, top, bottom, ink);
  c.hline(left, right, bottom, ink);

  const std::size_t nc = a.conditions.size(), ni = a.imperfections.size();
  const double group = static_cast<double>(right - left) / static_cast<double>(std::max<std::size_t>(nc, 1));
  const int box = std::max(6, static_cast<int>(group / (static_cast<double>(ni) + 1.5)));
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const int g0 = left + static_cast<int>(group * static_cast<double>(ci));
    const int first = g0 + static_cast<int>((group - static_cast<double>(box * ni)) / 2);
    const std::string& name = a.conditions[ci];
    c.text(g0 + static_cast<int>(group / 2) - c.text_width(name) / 2, bottom + 8, name, ink);
    for (std::size_t ii = 0; ii < ni; ++ii) {
      const study::Summary& s = a.cell(ci, ii);
      if (s.times_s.empty()) continue;
      const Rgb col = kColours[ii % 6];
      const int x0 = first + static_cast<int>(ii) * box + 3, x1 = x0 + box - 6, xm = (x0 + x1) / 2;
      const study::BoxStats& b = s.box;
      c.vline(xm, y_of(b.high), y_of(b.q3), ink);
      c.vline(xm, y_of(b.q1), y_of(b.low), ink);
      c.hline(xm - box / 5, xm + box / 5, y_of(b.high), ink);
      c.hline(xm - box / 5, xm + box / 5, y_of(b.low), ink);
      c.rect(x0, y_of(b.q3), x1, y_of(b.q1), col, 0.55f);
      c.outline(x0, y_of(b.q3), x1, y_of(b.q1), ink);
      c.hline(x0, x1, y_of(b.median) - 1, ink, 3);
      for (const double o : b.outliers) c.rect(xm - 1, y_of(o) - 1, xm + 1, y_of(o) + 1, ink);
    }
  }
  // The legend: one swatch per imperfection.
  int x = left;
  for (std::size_t ii = 0; ii < ni; ++ii) {
    c.rect(x, height - 24, x + 12, height - 14, kColours[ii % 6], 0.55f);
    c.outline(x, height - 24, x + 12, height - 14, ink);
    c.text(x + 18, height - 26, a.imperfections[ii], ink);
    x += 30 + c.text_width(a.imperfections[ii]);
  }
  return image;
}

}  // namespace cs::report
