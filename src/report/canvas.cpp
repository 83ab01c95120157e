#include "cs/report/canvas.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace cs::report {

struct Canvas::Font {
  ImGuiContext* context = nullptr;
  ImFont* font = nullptr;
  unsigned char* atlas = nullptr;
  int atlas_w = 0, atlas_h = 0;
  Font() {
    // An ImGui context of our own, only for its font atlas; the caller's stays current.
    ImGuiContext* previous = ImGui::GetCurrentContext();
    context = ImGui::CreateContext();
    ImGui::SetCurrentContext(context);
    font = ImGui::GetIO().Fonts->AddFontDefault();
    ImGui::GetIO().Fonts->GetTexDataAsAlpha8(&atlas, &atlas_w, &atlas_h);
    ImGui::SetCurrentContext(previous);
  }
  ~Font() { ImGui::DestroyContext(context); }
};

Canvas::Canvas(int width, int height, std::vector<float>& rgb)
    : width_(width), height_(height), rgb_(rgb), font_(std::make_unique<Font>()) {}

Canvas::~Canvas() = default;

void Canvas::blend(int x, int y, Ink c, float alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  float* p = &rgb_[3 * (static_cast<std::size_t>(y) * width_ + x)];
  p[0] += alpha * (c.r - p[0]), p[1] += alpha * (c.g - p[1]), p[2] += alpha * (c.b - p[2]);
}

void Canvas::rect(int x0, int y0, int x1, int y1, Ink c, float alpha) {
  for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
    for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) blend(x, y, c, alpha);
}

void Canvas::hline(int x0, int x1, int y, Ink c, int thick) { rect(x0, y, x1, y + thick - 1, c); }
void Canvas::vline(int x, int y0, int y1, Ink c) { rect(x, y0, x, y1, c); }

void Canvas::outline(int x0, int y0, int x1, int y1, Ink c) {
  hline(x0, x1, y0, c), hline(x0, x1, y1, c), vline(x0, y0, y1, c), vline(x1, y0, y1, c);
}

int Canvas::text_width(const std::string& s) const {
  float w = 0;
  for (const char ch : s)
    if (const ImFontGlyph* g = font_->font->FindGlyph(static_cast<ImWchar>(ch))) w += g->AdvanceX;
  return static_cast<int>(std::ceil(w));
}

void Canvas::text(int x, int y, const std::string& s, Ink c) {
  float pen = static_cast<float>(x);
  const float aw = static_cast<float>(font_->atlas_w), ah = static_cast<float>(font_->atlas_h);
  for (const char ch : s) {
    const ImFontGlyph* g = font_->font->FindGlyph(static_cast<ImWchar>(ch));
    if (!g) continue;
    const int gx = static_cast<int>(std::lround(g->U0 * aw)), gy = static_cast<int>(std::lround(g->V0 * ah));
    const int gw = static_cast<int>(std::lround((g->U1 - g->U0) * aw));
    const int gh = static_cast<int>(std::lround((g->V1 - g->V0) * ah));
    for (int j = 0; j < gh; ++j)
      for (int i = 0; i < gw; ++i) {
        const float a = font_->atlas[(gy + j) * font_->atlas_w + gx + i] / 255.0f;
        if (a > 0) blend(static_cast<int>(pen + g->X0) + i, y + static_cast<int>(g->Y0) + j, c, a);
      }
    pen += g->AdvanceX;
  }
}

}  // namespace cs::report
