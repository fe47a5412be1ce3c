// Headless GL contexts behind one small interface. Each backend library is
// opened with dlopen on first use and never closed (Mesa does not support
// being unloaded while its threads or atexit handlers are alive).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gl_api.hpp"

namespace motionlab {
namespace render {

class GLContext {
 public:
  virtual ~GLContext() = default;
  // Binds the context to the calling thread; throws std::runtime_error on failure.
  virtual void make_current() = 0;
  // Unbinds it again. Every use is bracketed by make_current/release so that
  // OSMesa and EGL, which share Mesa's dispatch table in one process, never
  // see a stale "already current" context of the other backend.
  virtual void release() = 0;
  virtual const char* name() const = 0;
  // The GL entry points of this context (loaded once, after creation).
  const gl::Functions& gl() const { return gl_; }

 protected:
  gl::Functions gl_;
};

// Binds a context for the lifetime of the guard.
class CurrentContext {
 public:
  explicit CurrentContext(GLContext& c) : c_(c) { c_.make_current(); }
  ~CurrentContext() { c_.release(); }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  GLContext& c_;
};

// The backend a request names: "osmesa" or "egl" as given, or for "" the
// value of MOTIONLAB_GL_BACKEND, or "" (automatic) when that is unset.
// Throws std::invalid_argument (naming `backend` or the variable) otherwise.
std::string requested_backend(const std::string& backend);

// Creates a GL 3.3 core context. `backend` is "osmesa", "egl" or "" (auto:
// MOTIONLAB_GL_BACKEND if set, else OSMesa, else EGL). Throws
// std::invalid_argument for an unknown name, std::runtime_error when the
// backend cannot be used (with the reason and the packages to install).
std::unique_ptr<GLContext> create_context(const std::string& backend);

// Creates a context of exactly "osmesa" or "egl"; std::runtime_error carries
// only the backend's own reason (create_context adds the install hint).
std::unique_ptr<GLContext> create_backend_context(const std::string& name);
// What to install when no backend works.
const char* install_hint();

// True in a process forked (without exec) from one that had created a GL
// context. Mesa's driver threads do not survive fork(), and llvmpipe hangs
// in such a child even with fresh contexts, so no context is created there:
// the backends throw std::runtime_error with fork_message() instead.
bool forked_after_gl();
const char* fork_message();

}  // namespace render
}  // namespace motionlab
