// Draws a Scene with OpenGL 3.3 core into a (multisampled) framebuffer object
// and reads the result back.
//
// Creating a GL context and compiling shaders is most of the cost of a
// figure's first frame (llvmpipe JIT-compiles its shader variants per
// context), so these live in a per-thread cache instead of in each Figure:
// every thread keeps at most one context per backend, with its shader
// program, vertex buffer, glyph atlas texture and a few framebuffers, and a
// Figure borrows the calling thread's context for each render. Figures
// themselves hold no GL objects.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gl_context.hpp"
#include "scene.hpp"

namespace motionlab {
namespace render {
namespace detail {

// GL objects of one context. Every public call binds the context first and
// releases it afterwards (see GLContext::release for why).
class GLRenderer {
 public:
  explicit GLRenderer(std::unique_ptr<GLContext> ctx);
  ~GLRenderer();
  GLRenderer(const GLRenderer&) = delete;
  GLRenderer& operator=(const GLRenderer&) = delete;

  const char* backend() const { return ctx_->name(); }
  int max_size() const { return max_size_; }        // largest renderbuffer side
  int max_samples() const { return max_samples_; }  // largest MSAA sample count (>= 1)

  // Renders at width x height with `samples` (already clamped to
  // max_samples()) into `out` (RGB8, row 0 at the top).
  void draw(const Scene& scene, const Font& font, int width, int height, int samples,
            const Color& background, Image& out, double scale = 1.0);

  // Does not delete the GL objects or the context: for a process that was
  // forked, where the context's driver threads no longer exist.
  void abandon();

 private:
  // One framebuffer set per (size, samples); a few are kept so that figures
  // of two or three sizes alternate without reallocating.
  struct Target {
    int w = 0, h = 0, s = 0;
    gl::GLuint fbo_ms = 0, color_ms = 0, depth_ms = 0;  // multisampled (s > 1)
    gl::GLuint fbo = 0, color = 0, depth = 0;           // single-sample target / resolve
    std::uint64_t last_use = 0;
  };
  Target& target(int w, int h, int s);
  void destroy(Target& t);
  void check(const char* where);

  std::unique_ptr<GLContext> ctx_;
  const gl::Functions& g_;
  int max_size_ = 0, max_samples_ = 1;
  // One shader program per Mode.
  struct Program {
    gl::GLuint id = 0;
    gl::GLint u_size = -1, u_atlas = -1, u_light = -1, u_ambient = -1, u_wire = -1, u_wire_width = -1;
  };
  Program programs_[kModes];
  gl::GLuint vao_ = 0, vbo_ = 0, atlas_ = 0;
  std::vector<Target> targets_;
  std::uint64_t clock_ = 0;
  // Which font's atlas (id, version, size) the texture holds.
  std::uint64_t atlas_font_ = 0, atlas_version_ = 0;
  int atlas_w_ = 0, atlas_h_ = 0;
  std::vector<std::uint8_t> readback_;
  bool abandoned_ = false;
};

// The calling thread's renderer for `backend` ("osmesa", "egl" or "" for
// automatic, as in create_context), created on first use and kept until the
// thread exits. Throws like create_context.
GLRenderer& thread_renderer(const std::string& backend);

// The calling thread's font for `spec` (see Font::Font), created on first use.
Font& thread_font(const std::string& spec);

}  // namespace detail
}  // namespace render
}  // namespace motionlab
