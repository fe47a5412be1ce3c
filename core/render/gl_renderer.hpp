// Draws a Scene with OpenGL 3.3 core into a (multisampled) framebuffer object
// and reads the result back. One instance per Figure; every call assumes the
// figure's context is current.
#pragma once

#include <cstdint>

#include "gl_context.hpp"
#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {

class GLRenderer {
 public:
  GLRenderer(GLContext& ctx, int width, int height, int samples);
  ~GLRenderer();
  GLRenderer(const GLRenderer&) = delete;
  GLRenderer& operator=(const GLRenderer&) = delete;

  int samples() const { return samples_; }
  void draw(const Scene& scene, const Font& font, const Color& background, Image& out);

 private:
  void check(const char* where);
  GLContext& ctx_;
  const gl::Functions& g_;
  int width_, height_, samples_;
  gl::GLuint program_ = 0, vao_ = 0, vbo_ = 0, atlas_ = 0;
  gl::GLuint fbo_ms_ = 0, color_ms_ = 0, depth_ms_ = 0;  // multisampled target (samples > 1)
  gl::GLuint fbo_ = 0, color_ = 0, depth_ = 0;           // single-sample target / resolve
  gl::GLint u_size_ = -1, u_mode_ = -1, u_atlas_ = -1, u_light_ = -1, u_ambient_ = -1;
  std::uint64_t atlas_version_ = 0;
  int atlas_w_ = 0, atlas_h_ = 0;
  std::vector<std::uint8_t> readback_;
};

}  // namespace detail
}  // namespace render
}  // namespace motionlab
