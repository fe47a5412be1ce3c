// The extension module motionlab._core: calls every registered binder in
// priority order (see registry.hpp).
#include <algorithm>

#include <stdexcept>

#include "convert.hpp"
#include "registry.hpp"

PYBIND11_MODULE(_core, m) {
  m.attr("__version__") = "0.1.0";
  m.doc() = "motionlab C++ core (use the motionlab package rather than this module directly)";
  auto list = motionlab_py::binders();
  std::stable_sort(list.begin(), list.end(),
                   [](const auto& a, const auto& b) { return a.priority < b.priority; });
  for (const auto& b : list) b.init(m);
  // The seed rule of every binding (to_seed, convert.hpp) for the package's
  // pure-Python entry points (p003.plan_global), so they convert a seed the
  // same way: one rule, one place.
  m.def(
      "_seed", [](pybind11::handle seed) { return motionlab_py::to_seed(seed, "seed"); }, pybind11::arg("seed"),
      "The uint64 seed that ``seed`` (an int, a numpy.random.Generator or a SeedSequence) stands for.");
  // A core error may quote bytes of a user's file that are not UTF-8; the
  // default translation would then raise UnicodeDecodeError, not ValueError.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, motionlab_py::utf8_safe(e.what()).c_str());
    }
  });
}
