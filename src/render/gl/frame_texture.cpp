#include "frame_texture.h"

#include <epoxy/gl.h>

#include <algorithm>

namespace cs::render::gl {

void FrameTexture::clear() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0, width_ = height_ = 0;
}

void FrameTexture::make(int width, int height, bool drawn) {
  if (texture_ && width_ == width && height_ == height && drawn_ == drawn) return;
  clear();
  glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
  // Drawn frames average their samples in it: half floats keep 1/2048 where 8 bits would
  // round each sample to 1/255.
  glTextureStorage2D(texture_, 1, drawn ? GL_RGBA16F : GL_RGB32F, width, height);
  glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  width_ = width, height_ = height, drawn_ = drawn;
}

void FrameTexture::reserve_drawn(int width, int height) {
  make(width, height, true);
  bottom_up_ = true;
}

void FrameTexture::upload(const Frame& f) {
  make(f.width, f.height, false);
  bottom_up_ = false;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture_, 0, 0, 0, f.width, f.height, GL_RGB, GL_FLOAT, f.rgb.data());
}

std::vector<float> FrameTexture::read_rgb() const {
  std::vector<float> rgba(static_cast<std::size_t>(width_) * height_ * 4), rgb(static_cast<std::size_t>(width_) * height_ * 3);
  if (!texture_) return rgb;
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rgba.size() * sizeof(float)), rgba.data());
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t from = (static_cast<std::size_t>(bottom_up_ ? height_ - 1 - y : y) * width_ + x) * 4;
      const std::size_t to = (static_cast<std::size_t>(y) * width_ + x) * 3;
      std::copy_n(rgba.begin() + static_cast<std::ptrdiff_t>(from), 3, rgb.begin() + static_cast<std::ptrdiff_t>(to));
    }
  return rgb;
}

std::vector<float> read_window(int width, int height) {
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * 3), rgb(pixels.size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_FLOAT, pixels.data());
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y)  // GL's rows run up
    std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row), row,
                rgb.begin() + static_cast<std::ptrdiff_t>(y * row));
  return rgb;
}

}  // namespace cs::render::gl
