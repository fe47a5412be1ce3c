// Each binding file registers its init function with a priority, so the
// module is assembled from whatever binding files exist (no central list to
// edit) and types are registered before the modules whose signatures use them.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <vector>

namespace motionlab_py {

struct Binder {
  int priority;
  void (*init)(pybind11::module_&);
};

inline std::vector<Binder>& binders() {
  static std::vector<Binder> list;
  return list;
}

struct RegisterBinder {
  RegisterBinder(int priority, void (*init)(pybind11::module_&)) {
    binders().push_back({priority, init});
  }
};

}  // namespace motionlab_py

// Usage, at file scope in bind_<module>.cpp:
//   static void init_kinematics(py::module_& m) { ... }
//   MOTIONLAB_BIND(10, init_kinematics)
#define MOTIONLAB_BIND_CAT2(a, b) a##b
#define MOTIONLAB_BIND_CAT(a, b) MOTIONLAB_BIND_CAT2(a, b)
#define MOTIONLAB_BIND(priority, fn) \
  static ::motionlab_py::RegisterBinder MOTIONLAB_BIND_CAT(motionlab_binder_, __LINE__)(priority, fn);
