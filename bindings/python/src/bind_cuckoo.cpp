// Python bindings of the cuckoo optimisers COA, MCOA and EMCOA.
#include <sstream>

#include "convert.hpp"
#include "motionlab/cuckoo.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace motionlab_py {
// Shared with bind_evolution.cpp (same extension module).
std::shared_ptr<const Objective> objective_arg(py::handle cost, Eigen::Index dim, bool vectorized,
                                               bool& native);
VecX bound_arg(py::handle obj, const char* name, Eigen::Index n);
}  // namespace motionlab_py

namespace {

// One Python class per variant over the same optimiser.
struct COA : CuckooOptimizer {
  using CuckooOptimizer::CuckooOptimizer;
};
struct MCOA : CuckooOptimizer {
  using CuckooOptimizer::CuckooOptimizer;
};
struct EMCOA : CuckooOptimizer {
  using CuckooOptimizer::CuckooOptimizer;
};

py::array_t<double> vec_numpy(const std::vector<double>& v) {
  return to_numpy(VecX(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()))));
}

template <class T>
void bind_variant(py::module_& m, const char* name, CuckooVariant variant, const char* doc) {
  const auto& table = cuckoo_option_table(variant);
  publish(name, specs_of(table));
  py::class_<T>(m, name, with_options_doc(doc, specs_of(table)))
      .def(py::init([variant](py::handle lower, py::handle upper, const py::kwargs& kw) {
             VecX lo = to_vector(lower, "lower");
             VecX hi = bound_arg(upper, "upper", lo.size());
             return T(lo, hi, variant, options_from_kwargs(cuckoo_option_table(variant), kw));
           }),
           py::arg("lower"), py::arg("upper"))
      .def(
          "run",
          [](const T& c, py::handle cost, py::object seed, bool vectorized) {
            bool native = false;
            auto obj = objective_arg(cost, c.dim(), vectorized, native);
            const std::uint64_t s = seed.is_none() ? c.options().seed : to_seed(seed, "seed");
            // run() is const and works in the calling thread's workspace, so
            // two Python threads may run one optimiser at once.
            if (native) return without_gil([&] { return c.run(*obj, s); });
            return c.run(*obj, s);
          },
          py::arg("cost"), py::arg("seed") = py::none(), py::arg("vectorized") = true,
          R"doc(Minimise ``cost``: an ``ml.Objective`` (native, GIL released) or a Python
callable taking an (m, dim) array and returning m costs (``vectorized=False``:
one (dim,) array -> float). ``seed=None`` uses the ``seed`` option (0).
Returns a ``CuckooResult``; same seed, same result, bit for bit.

>>> import motionlab as ml
>>> opt = ml.MCOA([-5] * 2, [5] * 2, max_iterations=20)
>>> a = opt.run(ml.Sphere(2), seed=4)
>>> b = opt.run(lambda X: (X ** 2).sum(axis=1), seed=4)
>>> a.best_cost == b.best_cost and a.evaluations == b.evaluations
True
)doc")
      .def_property_readonly("dim", [](const T& c) { return c.dim(); },
                             "Number of variables.\n\n>>> import motionlab as ml\n>>> "
                             "ml.EMCOA([0, 0], [1, 1]).dim\n2")
      .def_property_readonly(
          "lower", [](const T& c) { return to_numpy(c.lower()); },
          "Lower bounds.\n\n>>> import motionlab as ml\n>>> ml.COA([0], [1]).lower.tolist()\n[0.0]")
      .def_property_readonly(
          "upper", [](const T& c) { return to_numpy(c.upper()); },
          "Upper bounds.\n\n>>> import motionlab as ml\n>>> ml.COA([0], [1]).upper.tolist()\n[1.0]")
      .def_property_readonly(
          "options", [](const T& c) { return options_dict(cuckoo_option_table(c.variant()), resolved(c.options(), c.variant())); },
          "The options as a dict (a copy, with the defaults resolved).\n\n"
          ">>> import motionlab as ml\n>>> ml.MCOA([0], [1]).options['motion_coefficient']\n0.8")
      .def("__repr__", [name](const T& c) {
        std::ostringstream s;
        s << name << "(dim=" << c.dim() << ", population=" << c.options().population
          << ", max_iterations=" << c.options().max_iterations << ")";
        return s.str();
      });
}

}  // namespace

static void init_cuckoo(py::module_& m) {
  py::enum_<CuckooStatus>(m, "CuckooStatus", R"doc(
Why a cuckoo run stopped: ``completed`` (it used its ``max_iterations``
budget: the normal end, not a failure), ``converged`` (the habitats'
variance fell below ``variance_tol``) or ``target_reached``.

>>> import motionlab as ml
>>> ml.CuckooStatus.converged.name
'converged'
)doc")
      .value("completed", CuckooStatus::completed)
      .value("converged", CuckooStatus::converged)
      .value("target_reached", CuckooStatus::target_reached);

  py::class_<CuckooResult>(m, "CuckooResult", R"doc(
Result of a cuckoo run: ``best`` (dim,), ``best_cost``, ``evaluations``
(initial habitats + per iteration the eggs and the moved habitats),
``iterations``, ``history`` (best cost so far, entry 0 = initial habitats,
never increasing), ``mc_history`` (mean motion coefficient per iteration)
and ``status``.

>>> import motionlab as ml
>>> r = ml.EMCOA([-5] * 2, [5] * 2, max_iterations=10).run(ml.Sphere(2))
>>> len(r.history) == r.iterations + 1, len(r.mc_history) == r.iterations
(True, True)
)doc")
      .def_property_readonly("status", [](const CuckooResult& r) { return r.status; },
                             "Why the run stopped.\n\n>>> import motionlab as ml\n>>> "
                             "ml.MCOA([0], [1], max_iterations=3, variance_tol=0).run(ml.Sphere(1))"
                             ".status.name\n'completed'")
      .def_property_readonly("best", [](const CuckooResult& r) { return to_numpy(r.best); },
                             "Best point found (dim,).\n\n>>> import motionlab as ml\n>>> "
                             "ml.COA([1, 1], [1, 1]).run(ml.Sphere(2)).best.tolist()\n[1.0, 1.0]")
      .def_property_readonly("best_cost", [](const CuckooResult& r) { return r.best_cost; },
                             "Its cost.\n\n>>> import motionlab as ml\n>>> "
                             "ml.COA([1, 1], [1, 1]).run(ml.Sphere(2)).best_cost\n2.0")
      .def_property_readonly("evaluations", [](const CuckooResult& r) { return r.evaluations; },
                             "Cost evaluations made.\n\n>>> import motionlab as ml\n>>> "
                             "ml.MCOA([0], [1], max_iterations=0).run(ml.Sphere(1)).evaluations\n14")
      .def_property_readonly("iterations", [](const CuckooResult& r) { return r.iterations; },
                             "Iterations run.\n\n>>> import motionlab as ml\n>>> "
                             "ml.MCOA([0], [1], max_iterations=2, variance_tol=0).run(ml.Sphere(1))"
                             ".iterations\n2")
      .def_property_readonly("history", [](const CuckooResult& r) { return vec_numpy(r.history); },
                             "Best cost so far per iteration (iterations + 1,).\n\n"
                             ">>> import motionlab as ml\n>>> h = ml.EMCOA([-1], [1], max_iterations=5,"
                             " variance_tol=0).run(ml.Sphere(1)).history\n>>> h.shape, "
                             "bool((h[1:] <= h[:-1]).all())\n((6,), True)")
      .def_property_readonly(
          "mc_history", [](const CuckooResult& r) { return vec_numpy(r.mc_history); },
          "Mean motion coefficient of each iteration's immigration (iterations,).\n\n"
          ">>> import motionlab as ml\n>>> ml.MCOA([-1], [1], max_iterations=2, variance_tol=0)"
          ".run(ml.Sphere(1)).mc_history.tolist()\n[0.8, 0.8]")
      .def("__repr__", [](const CuckooResult& r) {
        std::ostringstream s;
        s.precision(6);
        s << "CuckooResult(status=" << to_string(r.status) << ", best_cost=" << r.best_cost
          << ", evaluations=" << r.evaluations << ", iterations=" << r.iterations << ")";
        return s.str();
      });

  bind_variant<COA>(m, "COA", CuckooVariant::coa, R"doc(
Cuckoo optimisation algorithm (Rajabioun's original), minimising a cost in
the box [lower, upper]. Each iteration: eggs per cuckoo from a Boltzmann
share of the normalised costs, laid within the egg-laying radius; mothers
and eggs compete and the best ``max_population`` survive; k-means groups
them; every cuckoo but the best flies a random fraction
``motion_coefficient * U(0,1)`` (by default it may overshoot) of the way
to the best, per coordinate, scaled by eq. 3's distance to the nearer face
of the box (``immigration="eq3"``, the paper's form) or not (``"direct"``,
the default: measured better on the paper-003 maps). No
mutation step (that is MCOA).

Defaults are those of table 2 of the paper.

>>> import motionlab as ml
>>> r = ml.COA([-5] * 3, [5] * 3).run(ml.Sphere(3), seed=2)
>>> r.best_cost < 0.1
True
)doc");
  bind_variant<MCOA>(m, "MCOA", CuckooVariant::mcoa, R"doc(
Mutated cuckoo optimisation: COA with a fixed motion coefficient
(``motion_coefficient``, by default the paper's baseline) and a Gaussian mutation
``x += sigma * N(0, 1)`` per coordinate after the immigration
(``sigma``, absolute, in the variables' units).

>>> import motionlab as ml
>>> r = ml.MCOA([-5] * 3, [5] * 3).run(ml.Sphere(3), seed=2)
>>> r.best_cost < 0.1, r.iterations
(True, 100)
)doc");
  bind_variant<EMCOA>(m, "EMCOA", CuckooVariant::emcoa, R"doc(
MCOA with the non-uniform motion coefficient (eq. 5-6): per coordinate,
inside the fences ``[Q1 - 1.5 IQR, Q3 + 1.5 IQR]`` of the best group the
small ``|1 - U/b|**b``, outside the large ``|1 - U/b|**(-b-1)`` capped at
``mc_cap``; the paper's range of ``b`` is (0.5, 2]. No
``motion_coefficient``: it is drawn per coordinate.

>>> import motionlab as ml
>>> r = ml.EMCOA([-5] * 3, [5] * 3, b=1.0).run(ml.Sphere(3), seed=2)
>>> r.best_cost < 0.1
True
)doc");

  m.def(
      "emcoa_motion_coefficient",
      [](double U, double b, bool inside, double cap) {
        return emcoa_motion_coefficient(U, b, inside, cap);
      },
      py::arg("U"), py::arg("b"), py::arg("inside"), py::arg("cap") = 10.0,
      R"doc(EMCOA motion coefficient of eq. 5: ``|1 - U/b|**b`` inside the best group's
fences, ``min(|1 - U/b|**(-b-1), cap)`` outside. ``U`` in [0, 1].

>>> import motionlab as ml
>>> ml.emcoa_motion_coefficient(0.5, 1.0, True), ml.emcoa_motion_coefficient(0.5, 1.0, False)
(0.5, 4.0)
)doc");
  m.def(
      "cuckoo_immigrate",
      [](py::handle x, py::handle best, py::handle lower, py::handle upper, py::handle mc, py::handle u,
         py::handle form) {
        if (!py::isinstance<py::str>(form))
          throw py::value_error("immigration: expected 'eq3' or 'direct', got " + std::string(py::repr(form)));
        return cuckoo_immigrate(to_scalar(x, "x"), to_scalar(best, "best"), to_scalar(lower, "lower"),
                                to_scalar(upper, "upper"), to_scalar(mc, "mc"), to_scalar(u, "u"),
                                parse_cuckoo_immigration(form.cast<std::string>()));
      },
      py::arg("x"), py::arg("best"), py::arg("lower"), py::arg("upper"), py::arg("mc"), py::arg("u"),
      py::arg("immigration") = "eq3", R"doc(
One coordinate's immigration step of the cuckoo optimisers, before the
clip to the box, with the motion coefficient ``mc`` and the uniform draw
``u`` given: ``immigration="eq3"`` (the paper's eq. 3)
``x + mc * u * min(|x - upper|, |x - lower|) * (best - x)``, ``"direct"``
``x + mc * u * (best - x)``.

>>> import motionlab as ml
>>> round(ml.cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5), 6), round(ml.cuckoo_immigrate(4, 1, 0, 10, 0.8, 0.5, "direct"), 6)
(-0.8, 2.8)
)doc");
}

MOTIONLAB_BIND(26, init_cuckoo)
