#pragma once
// A rendered frame as a texture of the current context, for programs that show frames in a
// window (the viewer, the study) through Dear ImGui's draw lists: uploaded from a Frame, or
// drawn into on the GPU (GlRenderer::render_to_texture), never read back.
#include <vector>

#include <cs/render/frame.h>

namespace cs::render::gl {

class FrameTexture {
 public:
  FrameTexture() = default;
  ~FrameTexture() { clear(); }  // the context must still be current: else call clear() before
  FrameTexture(const FrameTexture&) = delete;
  FrameTexture& operator=(const FrameTexture&) = delete;

  // Copies the frame's colour in (the texture grows or shrinks to its size); rows top-down.
  void upload(const Frame& f);
  // Makes it width x height RGBA16F for the GPU to draw into; rows bottom-up, as GL draws.
  void reserve_drawn(int width, int height);
  // Whether row 0 is the bottom (drawn on the GPU) rather than the top (uploaded).
  [[nodiscard]] bool bottom_up() const { return bottom_up_; }
  // Deletes the texture (while its context is current).
  void clear();
  // Its colour as RGB floats, row 0 at the top, whichever way it was filled (a screenshot's
  // or a test's read-back; showing it needs none).
  [[nodiscard]] std::vector<float> read_rgb() const;
  [[nodiscard]] unsigned id() const { return texture_; }  // a GL texture name; 0 before the first upload
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  unsigned texture_ = 0;
  int width_ = 0, height_ = 0;
  bool bottom_up_ = false, drawn_ = false;  // drawn_: RGBA16F storage for drawing into
  void make(int width, int height, bool drawn);
};

// The current context's window (its default framebuffer, the frame about to be swapped)
// as RGB floats, row 0 at the top, for screenshots of what a program shows.
[[nodiscard]] std::vector<float> read_window(int width, int height);

}  // namespace cs::render::gl
