// OSMesa and EGL (surfaceless Mesa) backends, both loaded with dlopen.
#include "gl_context.hpp"

#include "motionlab/render.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace motionlab {
namespace render {
namespace gl {

std::string load_functions(Functions& f, ProcLoader loader, void* user) {
#define MOTIONLAB_GL_LOAD(ret, name, args)                                       \
  f.name = reinterpret_cast<ret(*) args>(loader("gl" #name, user));              \
  if (!f.name) return "gl" #name;
  MOTIONLAB_GL_FUNCTIONS(MOTIONLAB_GL_LOAD)
#undef MOTIONLAB_GL_LOAD
  return {};
}

}  // namespace gl

namespace {

// `env` names a variable that, when set and non-empty, replaces the list by
// one library (a path or a soname): to pick a particular Mesa build, or to
// simulate a machine without the backend (a file that does not exist).
void* open_first(const char* env, const char* const* names, std::string& tried) {
  if (const char* only = std::getenv(env); only && *only) {
    if (void* h = dlopen(only, RTLD_NOW | RTLD_LOCAL)) return h;
    tried = std::string(only) + " (from " + env + ")";
    return nullptr;
  }
  for (const char* const* n = names; *n; ++n) {
    if (void* h = dlopen(*n, RTLD_NOW | RTLD_LOCAL)) return h;
    tried += std::string(tried.empty() ? "" : ", ") + *n;
  }
  return nullptr;
}

template <class F>
F sym(void* lib, const char* name) {
  return reinterpret_cast<F>(dlsym(lib, name));
}

// ---- OSMesa ------------------------------------------------------------------
namespace osm {
using Context = void*;
constexpr int FORMAT = 0x22, DEPTH_BITS = 0x30, STENCIL_BITS = 0x31, ACCUM_BITS = 0x32,
              PROFILE = 0x33, CORE_PROFILE = 0x34, MAJOR = 0x36, MINOR = 0x37;

struct Api {
  Context (*CreateContextAttribs)(const int*, Context) = nullptr;
  unsigned char (*MakeCurrent)(Context, void*, unsigned, int, int) = nullptr;
  void (*DestroyContext)(Context) = nullptr;
  void* (*GetProcAddress)(const char*) = nullptr;
  std::string error;
};

const Api& api() {
  static Api a;
  static std::once_flag once;
  std::call_once(once, [] {
    static const char* const names[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so",
                                        nullptr};
    std::string tried;
    void* lib = open_first("MOTIONLAB_OSMESA_LIBRARY", names, tried);
    if (!lib) {
      a.error = "could not dlopen any of " + tried;
      return;
    }
    a.CreateContextAttribs = sym<decltype(a.CreateContextAttribs)>(lib, "OSMesaCreateContextAttribs");
    a.MakeCurrent = sym<decltype(a.MakeCurrent)>(lib, "OSMesaMakeCurrent");
    a.DestroyContext = sym<decltype(a.DestroyContext)>(lib, "OSMesaDestroyContext");
    a.GetProcAddress = sym<decltype(a.GetProcAddress)>(lib, "OSMesaGetProcAddress");
    if (!a.CreateContextAttribs || !a.MakeCurrent || !a.DestroyContext || !a.GetProcAddress)
      a.error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa >= 11.2 needed)";
  });
  return a;
}
}  // namespace osm

class OSMesaContext final : public GLContext {
 public:
  OSMesaContext() {
    const osm::Api& a = osm::api();
    if (!a.error.empty()) throw std::runtime_error(a.error);
    // The context only needs a colour buffer to be made current: all drawing
    // goes to framebuffer objects, so no depth/stencil/accum here.
    const int attribs[] = {osm::FORMAT, 0x1908 /* GL_RGBA */, osm::DEPTH_BITS, 0,
                           osm::STENCIL_BITS, 0, osm::ACCUM_BITS, 0,
                           osm::PROFILE, osm::CORE_PROFILE, osm::MAJOR, 3, osm::MINOR, 3, 0};
    ctx_ = a.CreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesaCreateContextAttribs failed for a 3.3 core profile");
    buffer_.assign(4 * 4 * 4, 0);
    try {
      make_current();
      const std::string missing = gl::load_functions(
          gl_, [](const char* n, void*) { return osm::api().GetProcAddress(n); }, nullptr);
      if (!missing.empty()) throw std::runtime_error("OSMesa does not provide " + missing);
      release();
    } catch (...) {
      release();
      a.DestroyContext(ctx_);
      throw;
    }
  }
  ~OSMesaContext() override {
    const osm::Api& a = osm::api();
    // Mesa may still be drawing asynchronously (llvmpipe threads); finish
    // before the context and its buffer go away.
    if (a.MakeCurrent(ctx_, buffer_.data(), gl::UNSIGNED_BYTE, 4, 4) && gl_.Finish) gl_.Finish();
    release();
    a.DestroyContext(ctx_);
  }
  void make_current() override {
    if (!osm::api().MakeCurrent(ctx_, buffer_.data(), gl::UNSIGNED_BYTE, 4, 4))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  void release() override { osm::api().MakeCurrent(nullptr, nullptr, 0, 0, 0); }
  const char* name() const override { return "osmesa"; }

 private:
  osm::Context ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;
};

// ---- EGL -----------------------------------------------------------------------
namespace egl {
using Display = void*;
using Config = void*;
using Context = void*;
using Int = std::int32_t;
using Boolean = unsigned int;
constexpr Int NONE = 0x3038, EXTENSIONS = 0x3055, RENDERABLE_TYPE = 0x3040, SURFACE_TYPE = 0x3033, OPENGL_BIT = 0x0008,
              OPENGL_API = 0x30A2, MAJOR = 0x3098, MINOR = 0x30FB, PROFILE_MASK = 0x30FD,
              CORE_BIT = 0x1, PLATFORM_SURFACELESS_MESA = 0x31DD;

struct Api {
  void* (*GetProcAddress)(const char*) = nullptr;
  Display (*GetPlatformDisplay)(unsigned, void*, const Int*) = nullptr;  // EXT flavour
  Boolean (*Initialize)(Display, Int*, Int*) = nullptr;
  const char* (*QueryString)(Display, Int) = nullptr;
  Boolean (*BindAPI)(unsigned) = nullptr;
  Boolean (*ChooseConfig)(Display, const Int*, Config*, Int, Int*) = nullptr;
  Context (*CreateContext)(Display, Config, Context, const Int*) = nullptr;
  Boolean (*MakeCurrent)(Display, void*, void*, Context) = nullptr;
  Boolean (*DestroyContext)(Display, Context) = nullptr;
  Int (*GetError)() = nullptr;
  Display display = nullptr;
  Config config = nullptr;
  std::string error;
};

bool has_extension(const char* list, const char* ext) {
  if (!list) return false;
  const size_t n = std::strlen(ext);
  for (const char* p = list; (p = std::strstr(p, ext)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// The display is initialised once per process and never terminated:
// eglTerminate would invalidate the contexts of every live figure.
const Api& api() {
  static Api a;
  static std::once_flag once;
  std::call_once(once, [] {
    static const char* const names[] = {"libEGL.so.1", "libEGL.so", nullptr};
    std::string tried;
    void* lib = open_first("MOTIONLAB_EGL_LIBRARY", names, tried);
    if (!lib) {
      a.error = "could not dlopen any of " + tried;
      return;
    }
    a.GetProcAddress = sym<decltype(a.GetProcAddress)>(lib, "eglGetProcAddress");
    a.Initialize = sym<decltype(a.Initialize)>(lib, "eglInitialize");
    a.QueryString = sym<decltype(a.QueryString)>(lib, "eglQueryString");
    a.BindAPI = sym<decltype(a.BindAPI)>(lib, "eglBindAPI");
    a.ChooseConfig = sym<decltype(a.ChooseConfig)>(lib, "eglChooseConfig");
    a.CreateContext = sym<decltype(a.CreateContext)>(lib, "eglCreateContext");
    a.MakeCurrent = sym<decltype(a.MakeCurrent)>(lib, "eglMakeCurrent");
    a.DestroyContext = sym<decltype(a.DestroyContext)>(lib, "eglDestroyContext");
    a.GetError = sym<decltype(a.GetError)>(lib, "eglGetError");
    if (!a.GetProcAddress || !a.Initialize || !a.QueryString || !a.BindAPI || !a.ChooseConfig ||
        !a.CreateContext || !a.MakeCurrent || !a.DestroyContext || !a.GetError) {
      a.error = "libEGL lacks core EGL entry points";
      return;
    }
    const char* client = a.QueryString(nullptr, EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
      a.error = "EGL has no EGL_MESA_platform_surfaceless (headless Mesa EGL needed)";
      return;
    }
    // Prefer the EXT entry point: it exists on EGL 1.4 and 1.5 alike.
    a.GetPlatformDisplay = reinterpret_cast<decltype(a.GetPlatformDisplay)>(
        a.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (!a.GetPlatformDisplay) {
      a.error = "EGL has no eglGetPlatformDisplayEXT";
      return;
    }
    Display d = a.GetPlatformDisplay(PLATFORM_SURFACELESS_MESA, nullptr, nullptr);
    Int major = 0, minor = 0;
    if (!d || !a.Initialize(d, &major, &minor)) {
      a.error = "eglInitialize failed on the surfaceless platform (EGL error 0x" +
                std::to_string(a.GetError()) + ")";
      return;
    }
    if (!has_extension(a.QueryString(d, EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      a.error = "EGL display has no EGL_KHR_surfaceless_context";
      return;
    }
    // EGL_SURFACE_TYPE defaults to windows, which the surfaceless platform
    // has none of; ask for no surface type at all.
    const Int cfg_attribs[] = {SURFACE_TYPE, 0, RENDERABLE_TYPE, OPENGL_BIT, NONE};
    Int n = 0;
    if (!a.ChooseConfig(d, cfg_attribs, &a.config, 1, &n) || n < 1) {
      if (!has_extension(a.QueryString(d, EXTENSIONS), "EGL_KHR_no_config_context")) {
        a.error = "eglChooseConfig found no desktop OpenGL config";
        return;
      }
      a.config = nullptr;  // EGL_NO_CONFIG_KHR: fine, we never create surfaces
    }
    a.display = d;
  });
  return a;
}
}  // namespace egl

class EGLContext final : public GLContext {
 public:
  EGLContext() {
    const egl::Api& a = egl::api();
    if (!a.error.empty()) throw std::runtime_error(a.error);
    if (!a.BindAPI(egl::OPENGL_API)) throw std::runtime_error("eglBindAPI(EGL_OPENGL_API) failed");
    const egl::Int attribs[] = {egl::MAJOR, 3, egl::MINOR, 3, egl::PROFILE_MASK, egl::CORE_BIT,
                                egl::NONE};
    ctx_ = a.CreateContext(a.display, a.config, nullptr, attribs);
    if (!ctx_) throw std::runtime_error("eglCreateContext failed for a 3.3 core profile");
    try {
      make_current();
      const std::string missing = gl::load_functions(
          gl_, [](const char* n, void*) { return egl::api().GetProcAddress(n); }, nullptr);
      if (!missing.empty()) throw std::runtime_error("EGL does not provide " + missing);
      release();
    } catch (...) {
      release();
      a.DestroyContext(a.display, ctx_);
      throw;
    }
  }
  ~EGLContext() override {
    const egl::Api& a = egl::api();
    a.BindAPI(egl::OPENGL_API);
    if (a.MakeCurrent(a.display, nullptr, nullptr, ctx_) && gl_.Finish) gl_.Finish();
    release();
    a.DestroyContext(a.display, ctx_);
  }
  void make_current() override {
    const egl::Api& a = egl::api();
    // The bound API is per-thread state, so bind it on every call.
    a.BindAPI(egl::OPENGL_API);
    if (!a.MakeCurrent(a.display, nullptr, nullptr, ctx_))
      throw std::runtime_error("eglMakeCurrent (surfaceless) failed");
  }
  void release() override {
    const egl::Api& a = egl::api();
    a.BindAPI(egl::OPENGL_API);
    a.MakeCurrent(a.display, nullptr, nullptr, nullptr);
  }
  const char* name() const override { return "egl"; }

 private:
  egl::Context ctx_ = nullptr;
};

// The process that created the first context (0: none yet); a forked child
// inherits its parent's value (see forked_after_gl).
std::atomic<pid_t> g_gl_pid{0};

std::unique_ptr<GLContext> make(const std::string& name) {
  if (forked_after_gl()) throw std::runtime_error(fork_message());
  std::unique_ptr<GLContext> c;
  if (name == "osmesa")
    c = std::make_unique<OSMesaContext>();
  else
    c = std::make_unique<EGLContext>();
  pid_t none = 0;
  g_gl_pid.compare_exchange_strong(none, getpid());
  return c;
}

const char* kInstallHint =
    "install Mesa's offscreen libraries (Debian/Ubuntu: apt-get install libosmesa6 for OSMesa, or "
    "apt-get install libegl1 libgl1-mesa-dri for EGL); everything else in motionlab works without them";

}  // namespace

std::unique_ptr<GLContext> create_backend_context(const std::string& name) {
  if (name != "osmesa" && name != "egl")
    throw std::invalid_argument("backend: must be 'osmesa' or 'egl', got '" + name + "'");
  return make(name);
}

const char* install_hint() { return kInstallHint; }

bool forked_after_gl() {
  const pid_t p = g_gl_pid.load();
  return p != 0 && p != getpid();
}

const char* fork_message() {
  return "this process was forked after OpenGL was used in its parent, and Mesa cannot render in such a "
         "child (it would hang); start worker processes with multiprocessing's 'spawn' start method "
         "(multiprocessing.get_context('spawn')), or render only in the parent";
}

std::string requested_backend(const std::string& backend) {
  std::string want = backend;
  if (want.empty()) {
    if (const char* env = std::getenv("MOTIONLAB_GL_BACKEND")) want = env;
    if (!want.empty() && want != "osmesa" && want != "egl")
      throw std::invalid_argument("MOTIONLAB_GL_BACKEND: must be 'osmesa' or 'egl', got '" +
                                  want + "'");
  } else if (want != "osmesa" && want != "egl") {
    throw std::invalid_argument("backend: must be 'osmesa', 'egl' or None, got '" + want + "'");
  }
  return want;
}

std::unique_ptr<GLContext> create_context(const std::string& backend) {
  const std::string want = requested_backend(backend);
  if (!want.empty()) {
    try {
      return make(want);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("OpenGL backend '" + want + "' is not usable: " + e.what() + "; " +
                               kInstallHint);
    }
  }
  std::string reasons;
  for (const char* name : {"osmesa", "egl"}) {
    try {
      return make(name);
    } catch (const std::runtime_error& e) {
      reasons += std::string(reasons.empty() ? "" : "; ") + name + ": " + e.what();
    }
  }
  throw std::runtime_error("no OpenGL backend available (" + reasons + "); " + kInstallHint);
}

std::vector<std::string> available_backends() {
  // Probing creates a context, so do it once per process.
  static std::vector<std::string> found;
  static std::once_flag once;
  std::call_once(once, [] {
    for (const char* name : {"osmesa", "egl"}) {
      try {
        make(name);
        found.emplace_back(name);
      } catch (const std::exception&) {
      }
    }
  });
  return found;
}

}  // namespace render
}  // namespace motionlab
