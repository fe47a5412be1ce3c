// The extension module motionlab._core: calls every registered binder in
// priority order (see registry.hpp).
#include <algorithm>

#include "registry.hpp"

PYBIND11_MODULE(_core, m) {
  m.attr("__version__") = "0.1.0";
  m.doc() = "motionlab C++ core (use the motionlab package rather than this module directly)";
  auto list = motionlab_py::binders();
  std::stable_sort(list.begin(), list.end(),
                   [](const auto& a, const auto& b) { return a.priority < b.priority; });
  for (const auto& b : list) b.init(m);
}
