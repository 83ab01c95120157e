#include "frame_targets.h"

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace cs::render::gl {

void FrameTargets::release() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  if (attachments_) glDeleteTextures(attachments_, colour_);
  if (depth_fbo_) glDeleteFramebuffers(1, &depth_fbo_);
  if (depth_copy_) glDeleteTextures(1, &depth_copy_);
  fbo_ = depth_ = depth_copy_ = depth_fbo_ = 0;
  for (unsigned& c : colour_) c = 0;
  width_ = height_ = attachments_ = 0;
  has_depth_copy_ = display_ = false;
}

void FrameTargets::ensure(int width, int height, int attachments, bool depth_copy, bool display) {
  if (fbo_ && width == width_ && height == height_ && attachments == attachments_ && depth_copy == has_depth_copy_ &&
      display == display_)
    return;
  release();
  display_ = display;
  glCreateTextures(GL_TEXTURE_2D, attachments, colour_);
  glCreateFramebuffers(1, &fbo_);
  attachments_ = attachments, width_ = width, height_ = height, has_depth_copy_ = depth_copy;
  GLenum draw_buffers[kMaxAttachments];
  for (int i = 0; i < attachments; ++i) {
    glTextureStorage2D(colour_[i], 1, i == 0 && display ? GL_RGBA8 : GL_RGBA32F, width, height);
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0 + i, colour_[i], 0);
    draw_buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  glCreateRenderbuffers(1, &depth_);
  glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT32F, width, height);
  glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (depth_copy) {
    glCreateTextures(GL_TEXTURE_2D, 1, &depth_copy_);
    glTextureStorage2D(depth_copy_, 1, GL_DEPTH_COMPONENT32F, width, height);
    glTextureParameteri(depth_copy_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(depth_copy_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCreateFramebuffers(1, &depth_fbo_);
    glNamedFramebufferTexture(depth_fbo_, GL_DEPTH_ATTACHMENT, depth_copy_, 0);
  }
  glNamedFramebufferDrawBuffers(fbo_, attachments, draw_buffers);
  if (glGetError() == GL_OUT_OF_MEMORY || glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw std::runtime_error("cannot allocate a " + std::to_string(width) + "x" + std::to_string(height) +
                             " frame on the GPU");
  }
}

}  // namespace cs::render::gl
