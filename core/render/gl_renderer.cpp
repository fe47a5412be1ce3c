// GL resources and the per-frame draw; see gl_renderer.hpp.
#include "gl_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

namespace motionlab {
namespace render {
namespace detail {
namespace {

// Pixel coordinates go straight to clip space; lit fragments use a two-sided
// Lambert term so surfaces seen from below are shaded too.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_uv;
uniform vec2 u_size;
out vec4 v_color;
out vec3 v_normal;
out vec2 v_uv;
void main() {
  gl_Position = vec4(2.0 * a_pos.x / u_size.x - 1.0, 1.0 - 2.0 * a_pos.y / u_size.y, a_pos.z, 1.0);
  v_color = a_color;
  v_normal = a_normal;
  v_uv = a_uv;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec4 v_color;
in vec3 v_normal;
in vec2 v_uv;
uniform int u_mode;
uniform sampler2D u_atlas;
uniform vec3 u_light;
uniform float u_ambient;
out vec4 frag;
void main() {
  vec4 c = v_color;
  if (u_mode == 1) {
    float d = abs(dot(normalize(v_normal), u_light));
    c.rgb *= u_ambient + (1.0 - u_ambient) * d;
  } else if (u_mode == 2) {
    c.a *= texture(u_atlas, v_uv / vec2(textureSize(u_atlas, 0))).r;
  }
  frag = c;
}
)";

}  // namespace

void GLRenderer::check(const char* where) {
  const gl::GLenum e = g_.GetError();
  if (e != gl::NO_ERROR)
    throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(e) + " in " + where +
                             " (" + ctx_.name() + ")");
}

GLRenderer::GLRenderer(GLContext& ctx, int width, int height, int samples)
    : ctx_(ctx), g_(ctx.gl()), width_(width), height_(height) {
  CurrentContext current(ctx_);
  gl::GLint max_size = 0, max_samples = 0;
  g_.GetIntegerv(gl::MAX_RENDERBUFFER_SIZE, &max_size);
  g_.GetIntegerv(gl::MAX_SAMPLES, &max_samples);
  if (width > max_size || height > max_size)
    invalid(width > max_size ? "width" : "height",
            "exceeds the GL limit of " + std::to_string(max_size) + " pixels");
  samples_ = std::max(1, std::min(samples, std::max(1, static_cast<int>(max_samples))));

  auto compile = [&](gl::GLenum type, const char* src) {
    const gl::GLuint s = g_.CreateShader(type);
    g_.ShaderSource(s, 1, &src, nullptr);
    g_.CompileShader(s);
    gl::GLint ok = 0;
    g_.GetShaderiv(s, gl::COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {0};
      g_.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("shader compilation failed: ") + log);
    }
    return s;
  };
  const gl::GLuint vs = compile(gl::VERTEX_SHADER, kVertexShader);
  const gl::GLuint fs = compile(gl::FRAGMENT_SHADER, kFragmentShader);
  program_ = g_.CreateProgram();
  g_.AttachShader(program_, vs);
  g_.AttachShader(program_, fs);
  g_.LinkProgram(program_);
  g_.DeleteShader(vs);
  g_.DeleteShader(fs);
  gl::GLint linked = 0;
  g_.GetProgramiv(program_, gl::LINK_STATUS, &linked);
  if (!linked) {
    char log[1024] = {0};
    g_.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader link failed: ") + log);
  }
  u_size_ = g_.GetUniformLocation(program_, "u_size");
  u_mode_ = g_.GetUniformLocation(program_, "u_mode");
  u_atlas_ = g_.GetUniformLocation(program_, "u_atlas");
  u_light_ = g_.GetUniformLocation(program_, "u_light");
  u_ambient_ = g_.GetUniformLocation(program_, "u_ambient");

  g_.GenVertexArrays(1, &vao_);
  g_.BindVertexArray(vao_);
  g_.GenBuffers(1, &vbo_);
  g_.BindBuffer(gl::ARRAY_BUFFER, vbo_);
  const gl::GLsizei stride = sizeof(Vertex);
  g_.VertexAttribPointer(0, 3, gl::FLOAT, gl::FALSE_, stride, reinterpret_cast<void*>(offsetof(Vertex, x)));
  g_.VertexAttribPointer(1, 3, gl::FLOAT, gl::FALSE_, stride, reinterpret_cast<void*>(offsetof(Vertex, nx)));
  g_.VertexAttribPointer(2, 4, gl::FLOAT, gl::FALSE_, stride, reinterpret_cast<void*>(offsetof(Vertex, r)));
  g_.VertexAttribPointer(3, 2, gl::FLOAT, gl::FALSE_, stride, reinterpret_cast<void*>(offsetof(Vertex, u)));
  for (gl::GLuint k = 0; k < 4; ++k) g_.EnableVertexAttribArray(k);

  g_.GenTextures(1, &atlas_);
  g_.BindTexture(gl::TEXTURE_2D, atlas_);
  // Glyphs are drawn at whole-pixel positions and native size, so nearest
  // sampling reproduces FreeType's antialiasing exactly.
  g_.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST);
  g_.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST);
  g_.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_EDGE);
  g_.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_EDGE);

  auto make_target = [&](gl::GLuint& fbo, gl::GLuint& color, gl::GLuint& depth, int s) {
    g_.GenFramebuffers(1, &fbo);
    g_.BindFramebuffer(gl::FRAMEBUFFER, fbo);
    g_.GenRenderbuffers(1, &color);
    g_.BindRenderbuffer(gl::RENDERBUFFER, color);
    if (s > 1) g_.RenderbufferStorageMultisample(gl::RENDERBUFFER, s, gl::RGBA8, width, height);
    else g_.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, width, height);
    g_.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, color);
    g_.GenRenderbuffers(1, &depth);
    g_.BindRenderbuffer(gl::RENDERBUFFER, depth);
    if (s > 1) g_.RenderbufferStorageMultisample(gl::RENDERBUFFER, s, gl::DEPTH_COMPONENT24, width, height);
    else g_.RenderbufferStorage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, width, height);
    g_.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, depth);
    if (g_.CheckFramebufferStatus(gl::FRAMEBUFFER) != gl::FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("framebuffer object incomplete (" + std::string(ctx_.name()) + ")");
  };
  make_target(fbo_, color_, depth_, 1);
  if (samples_ > 1) make_target(fbo_ms_, color_ms_, depth_ms_, samples_);
  check("setup");
}

GLRenderer::~GLRenderer() {
  std::unique_ptr<CurrentContext> current;
  try {
    current = std::make_unique<CurrentContext>(ctx_);
  } catch (...) {
    return;
  }
  const gl::GLuint fbos[] = {fbo_, fbo_ms_};
  const gl::GLuint rbs[] = {color_, depth_, color_ms_, depth_ms_};
  g_.BindFramebuffer(gl::FRAMEBUFFER, 0);
  g_.DeleteFramebuffers(2, fbos);
  g_.DeleteRenderbuffers(4, rbs);
  g_.DeleteTextures(1, &atlas_);
  g_.DeleteBuffers(1, &vbo_);
  g_.DeleteVertexArrays(1, &vao_);
  g_.DeleteProgram(program_);
}

void GLRenderer::draw(const Scene& sc, const Font& font, const Color& bg, Image& out) {
  CurrentContext current(ctx_);
  const gl::GLuint target = samples_ > 1 ? fbo_ms_ : fbo_;
  g_.BindFramebuffer(gl::FRAMEBUFFER, target);
  g_.Viewport(0, 0, width_, height_);
  g_.Disable(gl::SCISSOR_TEST);
  g_.DepthMask(gl::TRUE_);
  g_.ClearColor(float(bg.r), float(bg.g), float(bg.b), 1.0f);
  g_.ClearDepth(1.0);
  g_.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
  g_.Enable(gl::BLEND);
  // Keep destination alpha at 1 so the read-back colour is the composite.
  g_.BlendFuncSeparate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ONE_MINUS_SRC_ALPHA);
  g_.DepthFunc(gl::LEQUAL);
  g_.Disable(gl::CULL_FACE);

  g_.UseProgram(program_);
  g_.Uniform2f(u_size_, float(width_), float(height_));
  g_.Uniform1i(u_atlas_, 0);
  // Light slightly above and left of the viewer (view space, z to the eye):
  // the three visible faces of an axis-aligned cube get clearly different
  // brightness at the default camera, and slopes of a surface still read.
  const double lx = -0.15, ly = 0.4, lz = 0.9, ln = std::sqrt(lx * lx + ly * ly + lz * lz);
  g_.Uniform3f(u_light_, float(lx / ln), float(ly / ln), float(lz / ln));
  g_.Uniform1f(u_ambient_, 0.3f);
  g_.ActiveTexture(gl::TEXTURE0);
  g_.BindTexture(gl::TEXTURE_2D, atlas_);
  if (atlas_version_ != font.version() || atlas_w_ != font.atlas_width() || atlas_h_ != font.atlas_height()) {
    g_.PixelStorei(gl::UNPACK_ALIGNMENT, 1);
    g_.TexImage2D(gl::TEXTURE_2D, 0, static_cast<gl::GLint>(gl::R8), font.atlas_width(),
                  font.atlas_height(), 0, gl::RED, gl::UNSIGNED_BYTE, font.atlas().data());
    atlas_version_ = font.version();
    atlas_w_ = font.atlas_width();
    atlas_h_ = font.atlas_height();
  }

  g_.BindVertexArray(vao_);
  g_.BindBuffer(gl::ARRAY_BUFFER, vbo_);
  g_.BufferData(gl::ARRAY_BUFFER, static_cast<gl::GLsizeiptr>(sc.verts.size() * sizeof(Vertex)),
                sc.verts.empty() ? nullptr : sc.verts.data(), gl::STREAM_DRAW);
  int mode = -1;
  for (const Batch& b : sc.batches) {
    if (b.count == 0) continue;
    if (static_cast<int>(b.mode) != mode) {
      mode = static_cast<int>(b.mode);
      g_.Uniform1i(u_mode_, mode);
    }
    if (b.depth_test) g_.Enable(gl::DEPTH_TEST); else g_.Disable(gl::DEPTH_TEST);
    g_.DepthMask(b.depth_write ? gl::TRUE_ : gl::FALSE_);
    if (b.clip.on) {
      g_.Enable(gl::SCISSOR_TEST);
      // GL scissor boxes start at the bottom left.
      g_.Scissor(b.clip.x, height_ - (b.clip.y + b.clip.h), std::max(0, b.clip.w), std::max(0, b.clip.h));
    } else {
      g_.Disable(gl::SCISSOR_TEST);
    }
    g_.DrawArrays(gl::TRIANGLES, static_cast<gl::GLint>(b.first), static_cast<gl::GLsizei>(b.count));
  }
  g_.Disable(gl::SCISSOR_TEST);
  if (samples_ > 1) {
    g_.BindFramebuffer(gl::READ_FRAMEBUFFER, fbo_ms_);
    g_.BindFramebuffer(gl::DRAW_FRAMEBUFFER, fbo_);
    g_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, gl::COLOR_BUFFER_BIT, gl::NEAREST);
  }
  g_.BindFramebuffer(gl::FRAMEBUFFER, fbo_);
  g_.PixelStorei(gl::PACK_ALIGNMENT, 1);
  readback_.resize(static_cast<size_t>(width_) * height_ * 4);
  g_.ReadPixels(0, 0, width_, height_, gl::RGBA, gl::UNSIGNED_BYTE, readback_.data());
  check("draw");
  out.width = width_;
  out.height = height_;
  out.pixels.resize(static_cast<size_t>(width_) * height_ * 3);
  // GL rows start at the bottom; images start at the top.
  for (int r = 0; r < height_; ++r) {
    const std::uint8_t* src = readback_.data() + static_cast<size_t>(height_ - 1 - r) * width_ * 4;
    std::uint8_t* dst = out.pixels.data() + static_cast<size_t>(r) * width_ * 3;
    for (int c = 0; c < width_; ++c) {
      dst[3 * c] = src[4 * c];
      dst[3 * c + 1] = src[4 * c + 1];
      dst[3 * c + 2] = src[4 * c + 2];
    }
  }
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
