// Python bindings of the cuckoo optimisers COA, MCOA and EMCOA.
#include <sstream>

#include "convert.hpp"
#include "motionlab/cuckoo.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace motionlab_py {
// Shared with bind_evolution.cpp (same extension module).
std::shared_ptr<const Objective> objective_arg(py::handle cost, Eigen::Index dim, bool vectorized,
                                               bool& native);
double opt_double(py::handle v, const std::string& key);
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

const char* to_string(CuckooVariant v) {
  return v == CuckooVariant::coa ? "COA" : v == CuckooVariant::mcoa ? "MCOA" : "EMCOA";
}

CuckooOptions cuckoo_options(const py::kwargs& kw, CuckooVariant variant) {
  CuckooOptions o;
  for (auto item : kw) {
    const std::string k = py::str(item.first);
    py::handle v = item.second;
    const bool em = variant == CuckooVariant::emcoa;
    if (k == "population") o.population = to_int(v, k);
    else if (k == "max_eggs") o.max_eggs = to_int(v, k);
    else if (k == "min_eggs") o.min_eggs = to_int(v, k);
    else if (k == "alpha") o.alpha = opt_double(v, k);
    else if (k == "sigma") {
      if (variant == CuckooVariant::coa) throw py::value_error("sigma: COA has no mutation step (use MCOA)");
      o.sigma = opt_double(v, k);
    } else if (k == "b" && em) o.b = opt_double(v, k);
    else if (k == "mc_cap" && em) o.mc_cap = opt_double(v, k);
    else if (k == "motion_coefficient" && !em) {
      o.motion_coefficient = opt_double(v, k);
      if (o.motion_coefficient < 0.0) throw py::value_error("motion_coefficient: must be non-negative");
    } else if (k == "max_population") o.max_population = to_int(v, k);
    else if (k == "clusters") o.clusters = to_int(v, k);
    else if (k == "kmeans_iterations") o.kmeans_iterations = to_int(v, k);
    else if (k == "max_iterations") o.max_iterations = to_int(v, k);
    else if (k == "variance_tol") o.variance_tol = opt_double(v, k);
    else if (k == "target_cost") o.target_cost = opt_double(v, k);
    else if (k == "seed") o.seed = to_seed(v, k);
    else if (k == "immigration") {
      if (!py::isinstance<py::str>(v))
        throw py::value_error("immigration: expected 'eq3' or 'direct', got " + std::string(py::repr(v)));
      o.immigration = parse_cuckoo_immigration(v.cast<std::string>());
    } else throw py::value_error(k + ": unknown " + std::string(to_string(variant)) + " option");
  }
  return o;
}

py::dict options_dict(const CuckooOptimizer& c) {
  const CuckooOptions& o = c.options();
  py::dict d;
  d["population"] = o.population;
  d["max_eggs"] = o.max_eggs;
  d["min_eggs"] = o.min_eggs;
  d["alpha"] = o.alpha;
  if (c.variant() != CuckooVariant::coa) d["sigma"] = o.sigma;
  if (c.variant() == CuckooVariant::emcoa) {
    d["b"] = o.b;
    d["mc_cap"] = o.mc_cap;
  } else {
    d["motion_coefficient"] = c.fixed_motion_coefficient();
  }
  d["max_population"] = o.max_population < 0 ? 2 * o.population : o.max_population;
  d["clusters"] = o.clusters;
  d["kmeans_iterations"] = o.kmeans_iterations;
  d["max_iterations"] = o.max_iterations;
  d["variance_tol"] = o.variance_tol;
  d["target_cost"] = o.target_cost;
  d["seed"] = o.seed;
  d["immigration"] = to_string(o.immigration);
  return d;
}

py::array_t<double> vec_numpy(const std::vector<double>& v) {
  return to_numpy(VecX(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()))));
}

template <class T>
void bind_variant(py::module_& m, const char* name, CuckooVariant variant, const char* doc) {
  py::class_<T>(m, name, doc)
      .def(py::init([variant](py::handle lower, py::handle upper, const py::kwargs& kw) {
             VecX lo = to_vector(lower, "lower");
             VecX hi = bound_arg(upper, "upper", lo.size());
             return T(lo, hi, variant, cuckoo_options(kw, variant));
           }),
           py::arg("lower"), py::arg("upper"))
      .def(
          "run",
          [](T& c, py::handle cost, py::object seed, bool vectorized) {
            bool native = false;
            auto obj = objective_arg(cost, c.dim(), vectorized, native);
            const std::uint64_t s = seed.is_none() ? c.options().seed : to_seed(seed, "seed");
            // A run writes into the optimiser's buffers, and two Python threads
            // may run one optimiser at once (the GIL is released, or switched
            // in a Python cost): each run works on its own copy.
            T local(c);
            if (native) {
              return without_gil([&] { return local.run(*obj, s); });  // copy out of the reused buffer
            }
            return local.run(*obj, s);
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
          "options", [](const T& c) { return options_dict(c); },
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
``motion_coefficient * U(0,1)`` (default 2, so it may overshoot) of the way
to the best, per coordinate, scaled by eq. 3's distance to the nearer face
of the box (``immigration="eq3"``, the paper's form) or not (``"direct"``,
the default: measured better on the paper-003 maps). No
mutation step (that is MCOA).

Options (defaults, table 2 of the paper): ``population=14``,
``max_eggs=6``, ``min_eggs=3``, ``alpha=5``, ``motion_coefficient=2``,
``max_population=2*population``, ``clusters=3``, ``kmeans_iterations=10``,
``max_iterations=100``, ``variance_tol=1e-12``, ``target_cost=-inf``,
``seed=0``, ``immigration="direct"``.

>>> import motionlab as ml
>>> r = ml.COA([-5] * 3, [5] * 3).run(ml.Sphere(3), seed=2)
>>> r.best_cost < 0.1
True
)doc");
  bind_variant<MCOA>(m, "MCOA", CuckooVariant::mcoa, R"doc(
Mutated cuckoo optimisation: COA with a fixed motion coefficient
(``motion_coefficient=0.8``, the paper's baseline) and a Gaussian mutation
``x += sigma * N(0, 1)`` per coordinate after the immigration
(``sigma=0.09``, absolute, in the variables' units). Other options as COA.

>>> import motionlab as ml
>>> r = ml.MCOA([-5] * 3, [5] * 3).run(ml.Sphere(3), seed=2)
>>> r.best_cost < 0.1, r.iterations
(True, 100)
)doc");
  bind_variant<EMCOA>(m, "EMCOA", CuckooVariant::emcoa, R"doc(
MCOA with the non-uniform motion coefficient (eq. 5-6): per coordinate,
inside the fences ``[Q1 - 1.5 IQR, Q3 + 1.5 IQR]`` of the best group the
small ``|1 - U/b|**b``, outside the large ``|1 - U/b|**(-b-1)`` capped at
``mc_cap=10``; ``b=1`` by default (the paper's range is (0.5, 2]). Other
options as MCOA (no ``motion_coefficient``).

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
