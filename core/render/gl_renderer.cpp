// GL resources and the per-frame draw; see gl_renderer.hpp.
#include "gl_renderer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include <unistd.h>

namespace motionlab {
namespace render {
namespace detail {
namespace {

// Pixel coordinates go straight to clip space; lit fragments use a two-sided
// Lambert term so surfaces seen from below are shaded too.
//
// One program per mode (flat, lit, text), each passing on only the inputs
// it uses: llvmpipe sets up and interpolates every varying per triangle and
// fragment, and runs both sides of a branch on a uniform with masks (so one
// program with a mode switch would sample the glyph atlas for every mesh
// fragment). The colour math is the same as in one program.
const char* kVertexShader = R"(
#define LIT (MODE == 1 || MODE == 3)
layout(location = 0) in vec3 a_pos;
layout(location = 2) in vec4 a_color;
uniform vec2 u_size;
out vec4 v_color;
#if LIT
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
#endif
#if MODE >= 2
layout(location = 3) in vec2 a_uv;
out vec2 v_uv;
#endif
void main() {
  gl_Position = vec4(2.0 * a_pos.x / u_size.x - 1.0, 1.0 - 2.0 * a_pos.y / u_size.y, a_pos.z, 1.0);
  v_color = a_color;
#if LIT
  v_normal = a_normal;
#endif
#if MODE >= 2
  v_uv = a_uv;
#endif
}
)";

// Grid modes: (u, v) are grid coordinates that are whole numbers on the
// wireframe's lines. A line's coverage of a pixel is that of a band
// u_wire_width pixels wide across the pixel (box filter), from the distance
// to the nearest line in pixels; the two families are blended one after the
// other, as two strokes of alpha u_wire.a would be.
const char* kFragmentShader = R"(
#define LIT (MODE == 1 || MODE == 3)
in vec4 v_color;
#if LIT
in vec3 v_normal;
uniform vec3 u_light;
uniform float u_ambient;
#endif
#if MODE == 2
in vec2 v_uv;
uniform sampler2D u_atlas;
#elif MODE >= 3
in vec2 v_uv;
uniform vec4 u_wire;
uniform float u_wire_width;
float line_coverage(float g) {
  float px = length(vec2(dFdx(g), dFdy(g)));
  float dist = abs(g - floor(g + 0.5)) / max(px, 1e-6);
  return clamp(min(u_wire_width, 0.5 * u_wire_width + 0.5 - dist), 0.0, 1.0);
}
#endif
out vec4 frag;
void main() {
  vec4 c = v_color;
#if LIT
  float d = abs(dot(normalize(v_normal), u_light));
  c.rgb *= u_ambient + (1.0 - u_ambient) * d;
#endif
#if MODE == 2
  c.a *= texture(u_atlas, v_uv / vec2(textureSize(u_atlas, 0))).r;
#elif MODE >= 3
  c.rgb = mix(c.rgb, u_wire.rgb, u_wire.a * line_coverage(v_uv.x));
  c.rgb = mix(c.rgb, u_wire.rgb, u_wire.a * line_coverage(v_uv.y));
#endif
  frag = c;
}
)";

}  // namespace

void GLRenderer::check(const char* where) {
  const gl::GLenum e = g_.GetError();
  if (e != gl::NO_ERROR)
    throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(e) + " in " + where +
                             " (" + ctx_->name() + ")");
}

GLRenderer::GLRenderer(std::unique_ptr<GLContext> ctx) : ctx_(std::move(ctx)), g_(ctx_->gl()) {
  CurrentContext current(*ctx_);
  gl::GLint max_size = 0, max_samples = 0;
  g_.GetIntegerv(gl::MAX_RENDERBUFFER_SIZE, &max_size);
  g_.GetIntegerv(gl::MAX_SAMPLES, &max_samples);
  max_size_ = static_cast<int>(max_size);
  max_samples_ = std::max(1, static_cast<int>(max_samples));

  // Compile and link errors come with the driver's log.
  auto require_ok = [](gl::GLuint object, gl::GLenum status, auto get, auto get_log, const char* what) {
    gl::GLint ok = 0;
    get(object, status, &ok);
    if (ok) return;
    char log[1024] = {0};
    get_log(object, sizeof log, nullptr, log);
    throw std::runtime_error(std::string(what) + log);
  };
  auto compile = [&](gl::GLenum type, const char* src) {
    const gl::GLuint s = g_.CreateShader(type);
    g_.ShaderSource(s, 1, &src, nullptr);
    g_.CompileShader(s);
    require_ok(s, gl::COMPILE_STATUS, g_.GetShaderiv, g_.GetShaderInfoLog, "shader compilation failed: ");
    return s;
  };
  for (int m = 0; m < kModes; ++m) {
    const std::string head = "#version 330 core\n#define MODE " + std::to_string(m) + "\n";
    const std::string vsrc = head + kVertexShader, fsrc = head + kFragmentShader;
    const gl::GLuint vs = compile(gl::VERTEX_SHADER, vsrc.c_str());
    const gl::GLuint fs = compile(gl::FRAGMENT_SHADER, fsrc.c_str());
    Program& p = programs_[m];
    p.id = g_.CreateProgram();
    g_.AttachShader(p.id, vs);
    g_.AttachShader(p.id, fs);
    g_.LinkProgram(p.id);
    g_.DeleteShader(vs);
    g_.DeleteShader(fs);
    require_ok(p.id, gl::LINK_STATUS, g_.GetProgramiv, g_.GetProgramInfoLog, "shader link failed: ");
    p.u_size = g_.GetUniformLocation(p.id, "u_size");
    p.u_atlas = g_.GetUniformLocation(p.id, "u_atlas");
    p.u_light = g_.GetUniformLocation(p.id, "u_light");
    p.u_ambient = g_.GetUniformLocation(p.id, "u_ambient");
    p.u_wire = g_.GetUniformLocation(p.id, "u_wire");
    p.u_wire_width = g_.GetUniformLocation(p.id, "u_wire_width");
  }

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
  check("setup");
}

void GLRenderer::abandon() {
  abandoned_ = true;
  (void)ctx_.release();  // deliberately leaked, see the header
}

void GLRenderer::destroy(Target& t) {
  const gl::GLuint fbos[] = {t.fbo, t.fbo_ms};
  const gl::GLuint rbs[] = {t.color, t.depth, t.color_ms, t.depth_ms};
  g_.BindFramebuffer(gl::FRAMEBUFFER, 0);
  g_.DeleteFramebuffers(2, fbos);  // zero names are ignored
  g_.DeleteRenderbuffers(4, rbs);
  t = Target{};
}

GLRenderer::~GLRenderer() {
  if (abandoned_) return;
  try {
    CurrentContext current(*ctx_);
    for (Target& t : targets_) destroy(t);
    g_.DeleteTextures(1, &atlas_);
    g_.DeleteBuffers(1, &vbo_);
    g_.DeleteVertexArrays(1, &vao_);
    for (const Program& p : programs_) g_.DeleteProgram(p.id);
  } catch (...) {
    // Could not bind: destroying the context below frees its objects anyway.
  }
  ctx_.reset();  // finishes pending GL work before the context goes
}

GLRenderer::Target& GLRenderer::target(int w, int h, int s) {
  ++clock_;
  for (Target& t : targets_)
    if (t.w == w && t.h == h && t.s == s) {
      t.last_use = clock_;
      return t;
    }
  // A 1024x768 target with 4 samples is about 30 MB; three bound the memory
  // a thread keeps while still covering a handful of figure sizes.
  constexpr size_t kMaxTargets = 3;
  if (targets_.size() >= kMaxTargets) {
    auto lru = std::min_element(targets_.begin(), targets_.end(),
                                [](const Target& a, const Target& b) { return a.last_use < b.last_use; });
    destroy(*lru);
    targets_.erase(lru);
  }
  Target t;
  t.w = w;
  t.h = h;
  t.s = s;
  t.last_use = clock_;
  auto make = [&](gl::GLuint& fbo, gl::GLuint& color, gl::GLuint* depth, int samples) {
    g_.GenFramebuffers(1, &fbo);
    g_.BindFramebuffer(gl::FRAMEBUFFER, fbo);
    g_.GenRenderbuffers(1, &color);
    g_.BindRenderbuffer(gl::RENDERBUFFER, color);
    if (samples > 1) g_.RenderbufferStorageMultisample(gl::RENDERBUFFER, samples, gl::RGBA8, w, h);
    else g_.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, w, h);
    g_.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, color);
    if (depth) {
      g_.GenRenderbuffers(1, depth);
      g_.BindRenderbuffer(gl::RENDERBUFFER, *depth);
      if (samples > 1) g_.RenderbufferStorageMultisample(gl::RENDERBUFFER, samples, gl::DEPTH_COMPONENT24, w, h);
      else g_.RenderbufferStorage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, w, h);
      g_.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, *depth);
    }
    if (g_.CheckFramebufferStatus(gl::FRAMEBUFFER) != gl::FRAMEBUFFER_COMPLETE) {
      destroy(t);
      throw std::runtime_error("framebuffer object incomplete (" + std::string(ctx_->name()) + ")");
    }
  };
  // With multisampling the single-sample target only receives the resolved
  // colour, so it needs no depth buffer.
  make(t.fbo, t.color, s > 1 ? nullptr : &t.depth, 1);
  if (s > 1) make(t.fbo_ms, t.color_ms, &t.depth_ms, s);
  targets_.push_back(t);
  return targets_.back();
}

void GLRenderer::draw(const Scene& sc, const Font& font, int fig_width, int fig_height, int samples,
                      const Color& bg, Image& out, double scale) {
  CurrentContext current(*ctx_);
  // The scene is in figure pixels; a scale draws it into a larger target
  // (print resolution) with every length, line width and glyph scaled.
  const int width = std::max(1, static_cast<int>(std::lround(fig_width * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(fig_height * scale)));
  const Target& tg = target(width, height, samples);
  g_.BindFramebuffer(gl::FRAMEBUFFER, samples > 1 ? tg.fbo_ms : tg.fbo);
  g_.Viewport(0, 0, width, height);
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

  // One light for GL and the vector writer (Scene::light).
  double lx, ly, lz;
  Scene::light(lx, ly, lz);
  for (const Program& p : programs_) {
    g_.UseProgram(p.id);
    g_.Uniform2f(p.u_size, float(fig_width), float(fig_height));
    if (p.u_atlas >= 0) g_.Uniform1i(p.u_atlas, 0);
    if (p.u_light >= 0) g_.Uniform3f(p.u_light, float(lx), float(ly), float(lz));
    if (p.u_ambient >= 0) g_.Uniform1f(p.u_ambient, float(Scene::kAmbient));
    if (p.u_wire >= 0)
      g_.Uniform4f(p.u_wire, float(kWireColor.r), float(kWireColor.g), float(kWireColor.b), float(kWireColor.a));
    if (p.u_wire_width >= 0) g_.Uniform1f(p.u_wire_width, float(kWireWidth));
  }
  g_.ActiveTexture(gl::TEXTURE0);
  g_.BindTexture(gl::TEXTURE_2D, atlas_);
  if (atlas_font_ != font.id() || atlas_version_ != font.version() || atlas_w_ != font.atlas_width() ||
      atlas_h_ != font.atlas_height()) {
    g_.PixelStorei(gl::UNPACK_ALIGNMENT, 1);
    g_.TexImage2D(gl::TEXTURE_2D, 0, static_cast<gl::GLint>(gl::R8), font.atlas_width(),
                  font.atlas_height(), 0, gl::RED, gl::UNSIGNED_BYTE, font.atlas().data());
    atlas_font_ = font.id();
    atlas_version_ = font.version();
    atlas_w_ = font.atlas_width();
    atlas_h_ = font.atlas_height();
  }

  g_.BindVertexArray(vao_);
  g_.BindBuffer(gl::ARRAY_BUFFER, vbo_);
  g_.BufferData(gl::ARRAY_BUFFER, static_cast<gl::GLsizeiptr>(sc.verts.size() * sizeof(Vertex)),
                sc.verts.empty() ? nullptr : sc.verts.data(), gl::STREAM_DRAW);
  int mode = -1, blend = -1;
  for (const Batch& b : sc.batches) {
    if (b.count == 0) continue;
    if (static_cast<int>(b.mode) != mode) {
      mode = static_cast<int>(b.mode);
      g_.UseProgram(programs_[mode].id);
    }
    // Opaque batches (every vertex alpha 1, no glyph coverage) skip blending:
    // it would give the source colour anyway, at the cost of reading and
    // mixing every covered sample.
    const int want = b.opaque && b.mode != Mode::text ? 0 : 1;
    if (want != blend) {
      blend = want;
      if (blend) g_.Enable(gl::BLEND); else g_.Disable(gl::BLEND);
    }
    if (b.depth_test) g_.Enable(gl::DEPTH_TEST); else g_.Disable(gl::DEPTH_TEST);
    g_.DepthMask(b.depth_write ? gl::TRUE_ : gl::FALSE_);
    if (b.clip.on) {
      g_.Enable(gl::SCISSOR_TEST);
      // GL scissor boxes start at the bottom left.
      const auto px = [scale](int v) { return static_cast<gl::GLint>(std::lround(v * scale)); };
      g_.Scissor(px(b.clip.x), height - px(b.clip.y + b.clip.h), std::max(0, px(b.clip.w)),
                 std::max(0, px(b.clip.h)));
    } else {
      g_.Disable(gl::SCISSOR_TEST);
    }
    g_.DrawArrays(gl::TRIANGLES, static_cast<gl::GLint>(b.first), static_cast<gl::GLsizei>(b.count));
  }
  g_.Disable(gl::SCISSOR_TEST);
  if (samples > 1) {
    g_.BindFramebuffer(gl::READ_FRAMEBUFFER, tg.fbo_ms);
    g_.BindFramebuffer(gl::DRAW_FRAMEBUFFER, tg.fbo);
    g_.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, gl::COLOR_BUFFER_BIT, gl::NEAREST);
  }
  g_.BindFramebuffer(gl::FRAMEBUFFER, tg.fbo);
  g_.PixelStorei(gl::PACK_ALIGNMENT, 1);
  readback_.resize(static_cast<size_t>(width) * height * 4);
  g_.ReadPixels(0, 0, width, height, gl::RGBA, gl::UNSIGNED_BYTE, readback_.data());
  // Leave no framebuffer bound: the next figure on this context may use
  // another target.
  g_.BindFramebuffer(gl::FRAMEBUFFER, 0);
  check("draw");
  out.width = width;
  out.height = height;
  out.pixels.resize(static_cast<size_t>(width) * height * 3);
  // GL rows start at the bottom; images start at the top.
  for (int r = 0; r < height; ++r) {
    const std::uint8_t* src = readback_.data() + static_cast<size_t>(height - 1 - r) * width * 4;
    std::uint8_t* dst = out.pixels.data() + static_cast<size_t>(r) * width * 3;
    for (int c = 0; c < width; ++c) {
      dst[3 * c] = src[4 * c];
      dst[3 * c + 1] = src[4 * c + 1];
      dst[3 * c + 2] = src[4 * c + 2];
    }
  }
}

// ---- per-thread cache ----------------------------------------------------------
namespace {

// Lifetime: the cache is a thread_local, so it is destroyed when its thread
// exits; each context is finished and destroyed on the thread that used it.
// For the main thread that happens inside exit(), where glibc runs
// thread_local destructors before atexit handlers and static destructors,
// i.e. while Mesa is still fully alive. A thread that ends later than that
// (a Python daemon thread stopped during interpreter shutdown) would race
// Mesa's own teardown, so once exit handlers have started the cache is
// deliberately leaked instead; so are the caches of threads still running
// when the process ends (the OS reclaims all of it).
//
// After fork() the child holds a copy of the parent's cache whose contexts
// belong to driver threads that do not exist in the child: those are
// abandoned (never touched again). Mesa's llvmpipe cannot render in such a
// child at all, with fresh contexts too (it hangs), so thread_renderer
// refuses with a clear error there (forked_after_gl); the child can still
// compute everything else and exit cleanly.
std::atomic<bool> g_exiting{false};

void watch_exit() {
  // Registered after the first context exists, so it runs before any exit
  // handler Mesa registered while creating it (handlers run last-in first-out).
  static std::once_flag once;
  std::call_once(once, [] { std::atexit([] { g_exiting = true; }); });
}

struct ThreadCache {
  pid_t pid = getpid();
  std::unique_ptr<GLRenderer> osmesa, egl;
  std::vector<std::pair<std::string, std::unique_ptr<Font>>> fonts;

  void abandon() {
    for (auto* r : {&osmesa, &egl})
      if (*r) {
        (*r)->abandon();
        r->reset();
      }
  }
  void abandon_if_forked() {
    if (pid == getpid()) return;
    abandon();
    pid = getpid();
  }
  ~ThreadCache() {
    abandon_if_forked();
    if (g_exiting) abandon();
    osmesa.reset();
    egl.reset();
  }
};

ThreadCache& cache() {
  thread_local ThreadCache c;
  c.abandon_if_forked();
  return c;
}

GLRenderer& slot(ThreadCache& c, const std::string& name) {
  std::unique_ptr<GLRenderer>& r = name == "osmesa" ? c.osmesa : c.egl;
  if (!r) {
    r = std::make_unique<GLRenderer>(create_backend_context(name));
    watch_exit();
  }
  return *r;
}

}  // namespace

GLRenderer& thread_renderer(const std::string& backend) {
  const std::string want = requested_backend(backend);
  if (forked_after_gl()) throw std::runtime_error(fork_message());  // not "no backend": both exist
  ThreadCache& c = cache();
  if (!want.empty()) {
    try {
      return slot(c, want);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("OpenGL backend '" + want + "' is not usable: " + e.what() + "; " +
                               install_hint());
    }
  }
  // Automatic: OSMesa when it works, else EGL (a failed backend is retried
  // on the next figure; both fail fast once their library is known missing).
  std::string reasons;
  for (const char* name : {"osmesa", "egl"}) {
    try {
      return slot(c, name);
    } catch (const std::runtime_error& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + name + ": " + e.what();
    }
  }
  throw std::runtime_error("no OpenGL backend available (" + reasons + "); " + install_hint());
}

Font& thread_font(const std::string& spec) {
  ThreadCache& c = cache();
  for (auto& f : c.fonts)
    if (f.first == spec) return *f.second;
  c.fonts.emplace_back(spec, std::make_unique<Font>(spec));
  return *c.fonts.back().second;
}

}  // namespace detail
}  // namespace render
}  // namespace motionlab
