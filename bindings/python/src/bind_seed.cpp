// motionlab._core._seed: the seed rule of to_seed (convert.hpp) for the
// package's pure-Python entry points, so they convert a seed the same way
// the bindings do (one rule, one place).
#include "convert.hpp"
#include "registry.hpp"

namespace py = pybind11;

static void init_seed(py::module_& m) {
  m.def(
      "_seed", [](py::handle seed) { return motionlab_py::to_seed(seed, "seed"); }, py::arg("seed"),
      "The uint64 seed that ``seed`` (an int, a numpy.random.Generator or a SeedSequence) stands for.");
}

MOTIONLAB_BIND(1, init_seed)
