// Releasing and retaking the GIL around pure C++ work, safely in daemon
// threads while the interpreter shuts down.
//
// Why not py::gil_scoped_release: once the interpreter is finalizing, a
// (daemon) thread that asks for the GIL back is ended by CPython with
// pthread_exit, which unwinds the thread's stack with a "forced unwind".
// That guard retakes the GIL in its destructor, and a destructor is
// noexcept unless it says otherwise, so the unwinding meets a noexcept
// boundary and std::terminate aborts the whole process ("terminate called
// without an active exception", exit code 134) as the main thread exits.
// ReleaseGil retakes the GIL in a destructor declared noexcept(false): the
// forced unwind passes through it and through pybind11 (which rethrows
// abi::__forced_unwind), and the thread ends quietly.
//
// Two cases remain where the GIL must not be asked for from a destructor:
//  * the thread is already unwinding a C++ exception (a second exception
//    leaving the destructor would terminate): if the interpreter is
//    finalizing, the thread then sleeps for good (CPython 3.14 does the
//    same with such threads), otherwise it retakes the GIL normally;
//  * a callback's AcquireGil was itself ended by pthread_exit: the unwind
//    arrives here without the GIL, and the destructor lets it pass.
//
// Use: `ReleaseGil nogil;` where `py::gil_scoped_release nogil;` was, and
// `AcquireGil gil;` in Python callbacks called from such a region.
#pragma once

#include <Python.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <optional>
#include <type_traits>
#include <utility>

#if defined(_WIN32)
#include <windows.h>
#else
#include <unistd.h>
#endif

namespace motionlab_py {

namespace detail_gil {

// Set while a callback waits for the GIL (see the header note).
inline thread_local bool acquiring = false;

inline bool interpreter_finalizing() {
#if PY_VERSION_HEX >= 0x030D0000
  return Py_IsFinalizing() != 0;
#else
  return _Py_IsFinalizing() != 0;
#endif
}

[[noreturn]] inline void sleep_forever() {
  for (;;) {
#if defined(_WIN32)
    Sleep(INFINITE);
#else
    pause();
#endif
  }
}

}  // namespace detail_gil

class ReleaseGil {
 public:
  ReleaseGil() : state_(PyEval_SaveThread()), uncaught_(std::uncaught_exceptions()) {}
  ReleaseGil(const ReleaseGil&) = delete;
  ReleaseGil& operator=(const ReleaseGil&) = delete;
  ~ReleaseGil() noexcept(false) {
    if (detail_gil::acquiring) return;  // forced unwind out of a callback's AcquireGil
    if (std::uncaught_exceptions() > uncaught_ && detail_gil::interpreter_finalizing())
      detail_gil::sleep_forever();
    PyEval_RestoreThread(state_);  // may end this thread by pthread_exit (see above)
  }

 private:
  PyThreadState* state_;
  int uncaught_;
};

// py::gil_scoped_acquire that marks the wait, for callbacks under ReleaseGil.
class AcquireGil {
 public:
  AcquireGil() { detail_gil::acquiring = false; }
  AcquireGil(const AcquireGil&) = delete;
  AcquireGil& operator=(const AcquireGil&) = delete;

 private:
  struct Mark {
    Mark() { detail_gil::acquiring = true; }
  } mark_;  // constructed before gil_: set while gil_ waits
  pybind11::gil_scoped_acquire gil_;
};

// Runs f() with the GIL released and returns its result. Use it instead of
// a ReleaseGil followed by `return f(...)` in the same scope: built with
// GCC 12 and LTO, the A* binding written that way still aborted in the
// forced unwind when its guard's destructor ran as part of the return
// statement (the same binding with the guard ending in a block, as here,
// does not). The result waits in an optional until the GIL is back.
template <class F>
auto without_gil(F&& f) -> decltype(f()) {
  using R = decltype(f());
  if constexpr (std::is_void_v<R>) {
    ReleaseGil nogil;
    f();
  } else {
    std::optional<R> result;
    {
      ReleaseGil nogil;
      result.emplace(f());
    }
    return std::move(*result);
  }
}

}  // namespace motionlab_py
