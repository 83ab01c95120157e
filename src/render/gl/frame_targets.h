#pragma once
// The attachments a frame draws into: colour (and AOVs, analyses) as RGBA32F, a depth
// buffer, and for volumes a copy of the depth to read. Kept from frame to frame while size
// and kind stay (the viewer's frames): new ones cost the driver fresh memory each frame
// (llvmpipe: about 30 MB to fault in at 1400x1050). Needs a current context.
namespace cs::render::gl {

class FrameTargets {
 public:
  static constexpr int kMaxAttachments = 5;
  FrameTargets() = default;
  ~FrameTargets() { release(); }
  FrameTargets(const FrameTargets&) = delete;
  FrameTargets& operator=(const FrameTargets&) = delete;

  // Makes them width x height with `attachments` colour attachments, all drawn to, and a
  // depth copy where asked; the colour as 8-bit RGBA where `display` (a frame shown, not read
  // back: the window has 8 bits, and a quarter of the memory traffic is a third of Phong's
  // frame on llvmpipe), else RGBA32F. Keeps the present ones where all that agrees. Throws
  // std::runtime_error where the GPU cannot hold them.
  void ensure(int width, int height, int attachments, bool depth_copy, bool display);
  void release();

  [[nodiscard]] unsigned fbo() const { return fbo_; }
  [[nodiscard]] unsigned colour(int i) const { return colour_[i]; }
  [[nodiscard]] unsigned depth_copy() const { return depth_copy_; }
  [[nodiscard]] unsigned depth_copy_fbo() const { return depth_fbo_; }

 private:
  int width_ = 0, height_ = 0, attachments_ = 0;
  bool has_depth_copy_ = false, display_ = false;
  unsigned fbo_ = 0, depth_ = 0, colour_[kMaxAttachments]{}, depth_copy_ = 0, depth_fbo_ = 0;
};

}  // namespace cs::render::gl
