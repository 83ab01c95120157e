#include "cs/report/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

namespace cs::report {
namespace {

struct Rgb {
  float r, g, b;
};

// Box colours per imperfection (Okabe-Ito: told apart with any colour vision).
const Rgb kColours[] = {{0.0f, 0.45f, 0.70f}, {0.90f, 0.62f, 0.0f}, {0.0f, 0.62f, 0.45f}, {0.80f, 0.47f, 0.65f},
                        {0.34f, 0.71f, 0.91f}, {0.84f, 0.37f, 0.0f}};

class Canvas {
 public:
  Canvas(int w, int h) : img_{w, h, std::vector<float>(static_cast<std::size_t>(w) * h * 3, 1.0f)} {
    // Labels in Dear ImGui's built-in font (ProggyClean, 13 px), rasterised by its atlas:
    // no window, no GL, just the glyphs.
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
    font_ = ImGui::GetIO().Fonts->AddFontDefault();
    ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&atlas_, &atlas_w_, &atlas_h_);
  }
  ~Canvas() { ImGui::DestroyContext(context_); }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void blend(int x, int y, Rgb c, float alpha = 1) {
    if (x < 0 || y < 0 || x >= img_.width || y >= img_.height) return;
    float* p = &img_.rgb[3 * (static_cast<std::size_t>(y) * img_.width + x)];
    p[0] += alpha * (c.r - p[0]), p[1] += alpha * (c.g - p[1]), p[2] += alpha * (c.b - p[2]);
  }
  void rect(int x0, int y0, int x1, int y1, Rgb c, float alpha = 1) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) blend(x, y, c, alpha);
  }
  void hline(int x0, int x1, int y, Rgb c, int thick = 1) { rect(x0, y, x1, y + thick - 1, c); }
  void vline(int x, int y0, int y1, Rgb c) { rect(x, y0, x, y1, c); }
  void outline(int x0, int y0, int x1, int y1, Rgb c) {
    hline(x0, x1, y0, c), hline(x0, x1, y1, c), vline(x0, y0, y1, c), vline(x1, y0, y1, c);
  }
  [[nodiscard]] int text_width(const std::string& s) const {
    float w = 0;
    for (const char ch : s)
      if (const ImFontGlyph* g = font_->FindGlyph(static_cast<ImWchar>(ch))) w += g->AdvanceX;
    return static_cast<int>(std::ceil(w));
  }
  // Text with its top-left corner at (x, y).
  void text(int x, int y, const std::string& s, Rgb c) {
    float pen = static_cast<float>(x);
    for (const char ch : s) {
      const ImFontGlyph* g = font_->FindGlyph(static_cast<ImWchar>(ch));
      if (!g) continue;
      const float aw = static_cast<float>(atlas_w_), ah = static_cast<float>(atlas_h_);
      const int gx = static_cast<int>(std::lround(g->U0 * aw)), gy = static_cast<int>(std::lround(g->V0 * ah));
      const int gw = static_cast<int>(std::lround((g->U1 - g->U0) * aw));
      const int gh = static_cast<int>(std::lround((g->V1 - g->V0) * ah));
      for (int j = 0; j < gh; ++j)
        for (int i = 0; i < gw; ++i) {
          const float a = atlas_[(gy + j) * atlas_w_ + gx + i] / 255.0f;
          if (a > 0) blend(static_cast<int>(pen + g->X0) + i, y + static_cast<int>(g->Y0) + j, c, a);
        }
      pen += g->AdvanceX;
    }
  }
  BoxPlotImage take() { return std::move(img_); }

 private:
  BoxPlotImage img_;
  ImGuiContext* context_ = nullptr;
  ImFont* font_ = nullptr;
  unsigned char* atlas_ = nullptr;
  int atlas_w_ = 0, atlas_h_ = 0;
};

}  // namespace

BoxPlotImage draw_box_plot(const study::StudyAnalysis& a, int width, int height) {
  Canvas c(width, height);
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
  return c.take();
}

}  // namespace cs::report
