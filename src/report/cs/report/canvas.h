#pragma once
// The one small drawing facility for pictures in reports: rectangles, lines and labels
// blended into an RGB float image (row 0 at the top), on the CPU. Labels are in Dear
// ImGui's built-in font (ProggyClean, 13 px), rasterised by its font atlas: no window, no GL.
#include <memory>
#include <string>
#include <vector>

namespace cs::report {

struct Ink {
  float r = 0, g = 0, b = 0;
};

class Canvas {
 public:
  // Draws into `rgb` (width * height * 3 floats), which must outlive the canvas.
  Canvas(int width, int height, std::vector<float>& rgb);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  // Pixels outside the image are skipped.
  void blend(int x, int y, Ink c, float alpha = 1);
  void rect(int x0, int y0, int x1, int y1, Ink c, float alpha = 1);  // corners inclusive
  void hline(int x0, int x1, int y, Ink c, int thick = 1);
  void vline(int x, int y0, int y1, Ink c);
  void outline(int x0, int y0, int x1, int y1, Ink c);
  [[nodiscard]] int text_width(const std::string& s) const;
  [[nodiscard]] static constexpr int text_height() { return 13; }
  // Text with its top-left corner at (x, y).
  void text(int x, int y, const std::string& s, Ink c);

 private:
  struct Font;
  int width_, height_;
  std::vector<float>& rgb_;
  std::unique_ptr<Font> font_;
};

}  // namespace cs::report
