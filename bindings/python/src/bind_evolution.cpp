// Python bindings of the batch Objective interface, the benchmark functions
// and the generic genetic algorithm. A cost is either a native ml.Objective
// (run with the GIL released) or any Python callable (run with the GIL held).
#include <sstream>

#include "convert.hpp"
#include "motionlab/evolution.hpp"
#include "motionlab/objectives.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace motionlab_py {

// A Python callable seen as an Objective. Vectorised: called once per batch
// with an (m, dim) array, must return m numbers. Otherwise called once per
// candidate with a (dim,) array, must return one number. NaN is rejected;
// +inf is a legal (worst) cost. Python exceptions propagate unchanged.
class PyCallableObjective : public Objective {
 public:
  PyCallableObjective(py::object f, Eigen::Index dim, bool vectorized)
      : f_(std::move(f)), dim_(dim), vectorized_(vectorized) {}
  Eigen::Index dim() const override { return dim_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override {
    AcquireGil gil;
    const Eigen::Index m = X.cols();
    if (vectorized_) {
      py::array_t<double> a({m, dim_});
      Eigen::Map<RowMat>(a.mutable_data(), m, dim_) = X.transpose();
      py::object r = f_(a);
      auto c = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(r);
      if (!c || c.dtype().kind() == 'O')
        throw py::value_error("cost: the callable must return an array of " + std::to_string(m) +
                              " numbers");
      const bool shape_ok = (c.ndim() == 1 && c.shape(0) == m) ||
                            (c.ndim() == 2 && c.shape(0) == m && c.shape(1) == 1) ||
                            (c.ndim() == 0 && m == 1);
      if (!shape_ok)
        throw py::value_error("cost: the callable returned " + std::to_string(c.size()) +
                              " values for " + std::to_string(m) +
                              " candidates (expected shape (m,); pass vectorized=False for a "
                              "function of one (dim,) vector)");
      const double* p = c.data();
      for (Eigen::Index j = 0; j < m; ++j) {
        if (std::isnan(p[j])) throw py::value_error("cost: the callable returned NaN");
        cost[j] = p[j];
      }
    } else {
      for (Eigen::Index j = 0; j < m; ++j) {
        py::array_t<double> a(dim_);
        std::copy(X.col(j).data(), X.col(j).data() + dim_, a.mutable_data());
        py::object r = f_(a);
        double v;
        try {
          v = r.cast<double>();
        } catch (const py::cast_error&) {
          throw py::value_error("cost: the callable must return a number");
        }
        if (std::isnan(v)) throw py::value_error("cost: the callable returned NaN");
        cost[j] = v;
      }
    }
  }

 private:
  py::object f_;
  Eigen::Index dim_;
  bool vectorized_;
};

// cost argument of the optimisers' run(): a native Objective or a callable.
// native tells the caller it may release the GIL.
std::shared_ptr<const Objective> objective_arg(py::handle cost, Eigen::Index dim, bool vectorized,
                                               bool& native) {
  if (py::isinstance<Objective>(cost)) {
    native = true;
    auto o = cost.cast<std::shared_ptr<Objective>>();
    require(o->dim() == dim, "cost",
            "dimension " + fmt(o->dim()) + " does not match the optimiser's " + fmt(dim));
    return o;
  }
  if (!PyCallable_Check(cost.ptr()))
    throw py::value_error("cost: must be an ml.Objective or a callable");
  native = false;
  return std::make_shared<PyCallableObjective>(py::reinterpret_borrow<py::object>(cost), dim,
                                               vectorized);
}

// A bound vector given as an array or a scalar (broadcast to n when n > 0).
VecX bound_arg(py::handle obj, const char* name, Eigen::Index n) {
  auto a = as_array(obj, name);
  if (a.ndim() == 0 && n > 0) return VecX::Constant(n, to_scalar(obj, name));
  return to_vector(obj, name, n);
}

}  // namespace motionlab_py

namespace {

std::string ga_result_repr(const GAResult& r) {
  std::ostringstream s;
  s.precision(6);
  s << "GAResult(status=" << to_string(r.status) << ", best_cost=" << r.best_cost
    << ", evaluations=" << r.evaluations << ", generations=" << r.generations << ")";
  return s.str();
}

// __call__ of an Objective: (dim,) -> float, (m, dim) -> (m,).
py::object objective_call(const Objective& o, py::handle X) {
  auto a = as_array(X, "X");
  const Eigen::Index n = o.dim();
  if (a.ndim() == 1) {
    VecX x = to_vector(X, "X", n);
    VecX c(1);
    o.evaluate(x, c);
    return py::float_(c[0]);
  }
  MatX M = to_matrix(X, "X", -1, n);
  MatX Xt = M.transpose();  // dim x m, one candidate per column
  py::array_t<double> out(M.rows());
  Eigen::Map<VecX> c(out.mutable_data(), M.rows());
  {
    ReleaseGil nogil;
    if (M.rows() > 0) o.evaluate(Xt, c);
  }
  return std::move(out);
}

template <class T>
void bind_test_function(py::module_& m, const char* name, const char* doc) {
  py::class_<T, Objective, std::shared_ptr<T>>(m, name, doc)
      .def(py::init([](py::handle dim) { return std::make_shared<T>(to_int(dim, "dim")); }),
           py::arg("dim"))
      .def_property_readonly(
          "optimum", [](const T& f) { return to_numpy(f.optimum()); },
          "The global minimiser (dim,).\n\n>>> import motionlab as ml\n>>> "
          "ml.Rosenbrock(2).optimum.tolist()\n[1.0, 1.0]")
      .def_property_readonly(
          "optimal_cost", [](const T& f) { return f.optimal_cost(); },
          "The global minimum.\n\n>>> import motionlab as ml\n>>> ml.Sphere(3).optimal_cost\n0.0")
      .def_property_readonly(
          "bound", [](const T& f) { return f.bound(); },
          "Half-width of the usual symmetric search box.\n\n>>> import motionlab as ml\n>>> "
          "ml.Rastrigin(2).bound\n5.12")
      .def("__repr__", [name](const T& f) {
        return std::string(name) + "(dim=" + std::to_string(f.dim()) + ")";
      });
}

}  // namespace

static void init_evolution(py::module_& m) {
  py::class_<Objective, std::shared_ptr<Objective>>(m, "Objective", R"doc(
A cost to minimise over real vectors, evaluated natively in batches (base
class of the built-in costs such as ``Sphere`` or a via-point path cost).
The optimisers call it with one candidate per column from C++, without the
GIL. From Python, call it with one candidate ``(dim,)`` (gives a float) or
with a batch of rows ``(m, dim)`` (gives ``(m,)``).

>>> import motionlab as ml
>>> f = ml.Sphere(2)
>>> isinstance(f, ml.Objective), f.dim
(True, 2)
>>> f([3.0, 4.0])
25.0
>>> f([[1.0, 0.0], [1.0, 1.0]]).tolist()
[1.0, 2.0]
)doc")
      .def_property_readonly("dim", &Objective::dim,
                             "Number of variables.\n\n>>> import motionlab as ml\n>>> "
                             "ml.Rastrigin(5).dim\n5")
      .def("__call__", &objective_call, py::arg("X"),
           "Cost of one candidate (dim,) -> float, or of the rows of (m, dim) -> (m,).\n\n"
           ">>> import motionlab as ml\n>>> ml.Rastrigin(1)([0.5])  # 0.25 - 10 cos(pi) + 10\n20.25");

  bind_test_function<Sphere>(m, "Sphere", R"doc(
Sphere function ``sum x_i^2``; minimum 0 at the origin.

>>> import motionlab as ml
>>> f = ml.Sphere(3)
>>> f([1.0, 2.0, 2.0]), f.optimum.tolist()
(9.0, [0.0, 0.0, 0.0])
)doc");
  bind_test_function<Rastrigin>(m, "Rastrigin", R"doc(
Rastrigin function ``10 n + sum (x_i^2 - 10 cos(2 pi x_i))``: a bowl covered
with a grid of local minima near the integers; global minimum 0 at the
origin, usual box [-5.12, 5.12]^n.

>>> import motionlab as ml
>>> f = ml.Rastrigin(2)
>>> f([0.0, 0.0]), f([1.0, 0.0])
(0.0, 1.0)
)doc");
  bind_test_function<Rosenbrock>(m, "Rosenbrock", R"doc(
Rosenbrock's banana valley ``sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2``;
minimum 0 at (1, ..., 1), usual box [-2.048, 2.048]^n.

>>> import motionlab as ml
>>> f = ml.Rosenbrock(2)
>>> f([1.0, 1.0]), f([0.0, 0.0])
(0.0, 1.0)
)doc");
  bind_test_function<Ackley>(m, "Ackley", R"doc(
Ackley function: nearly flat far away, one deep funnel at the origin
(minimum 0), usual box [-32.768, 32.768]^n.

>>> import motionlab as ml
>>> f = ml.Ackley(2)
>>> abs(f([0.0, 0.0])) < 1e-12
True
)doc");

  py::enum_<GAStatus>(m, "GAStatus", R"doc(
Why a GA run stopped: ``completed`` (all generations ran: the normal end,
not a failure) or ``target_reached`` (the best cost fell to
``target_cost``).

>>> import motionlab as ml
>>> ml.GAStatus.target_reached.name
'target_reached'
)doc")
      .value("completed", GAStatus::completed)
      .value("target_reached", GAStatus::target_reached);

  py::class_<GAResult>(m, "GAResult", R"doc(
Result of ``GA.run``: ``best`` (best individual ever evaluated, decoded),
``best_cost``, ``history`` (best cost of each generation, entry 0 = the
initial population), ``evaluations`` (exactly
``population + generations * (population - elites)``), ``generations``
(actually run) and ``status``.

>>> import motionlab as ml
>>> r = ml.GA.real([-1, -1], [1, 1], population=10, generations=5).run(ml.Sphere(2))
>>> r.evaluations, r.generations, len(r.history)
(55, 5, 6)
)doc")
      .def_property_readonly("status", [](const GAResult& r) { return r.status; },
                             "Why the run stopped.\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.real([0], [1], generations=1).run(ml.Sphere(1)).status.name\n"
                             "'completed'")
      .def_property_readonly("best", [](const GAResult& r) { return to_numpy(r.best); },
                             "Best individual (dim,).\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.real([2, 2], [2, 2]).run(ml.Sphere(2)).best.tolist()\n[2.0, 2.0]")
      .def_property_readonly("best_cost", [](const GAResult& r) { return r.best_cost; },
                             "Its cost.\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.real([2, 2], [2, 2]).run(ml.Sphere(2)).best_cost\n8.0")
      .def_property_readonly(
          "history",
          [](const GAResult& r) {
            return to_numpy(VecX(Eigen::Map<const VecX>(r.history.data(), r.history.size())));
          },
          "Best cost per generation (generations + 1,).\n\n>>> import motionlab as ml\n>>> "
          "h = ml.GA.real([-1], [1], generations=4).run(ml.Sphere(1)).history\n>>> h.shape, "
          "bool((h[1:] <= h[:-1]).all())\n((5,), True)")
      .def_property_readonly("evaluations", [](const GAResult& r) { return r.evaluations; },
                             "Cost evaluations made.\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.real([0], [1], generations=2).run(ml.Sphere(1)).evaluations  "
                             "# 30 + 2 * 29\n88")
      .def_property_readonly("generations", [](const GAResult& r) { return r.generations; },
                             "Generations run.\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.real([0], [1], generations=3).run(ml.Sphere(1)).generations\n3")
      .def("__repr__", &ga_result_repr);

  publish("GA.real", specs_of(ga_option_table(Coding::real)));
  publish("GA.binary", specs_of(ga_option_table(Coding::binary)));
  py::class_<GeneticAlgorithm>(m, "GA", R"doc(
Genetic algorithm minimising a cost, binary-coded (``GA.binary``: one
substring per variable, first bit the sign, the rest an unsigned magnitude
``u``, value ``±u * scale``) or real-coded inside a box (``GA.real``: blend
crossover and Gaussian mutation, clipped).

Options by name: ``GA.real`` and ``GA.binary`` list theirs with defaults and
ranges (``docs/options.md``). Roulette on a minimisation weighs individual
``i`` by ``(c_max - c_i) + (c_max - c_min) / population``.

>>> import motionlab as ml
>>> ga = ml.GA.real([-5] * 3, [5] * 3, population=40, generations=60, crossover="blend")
>>> r = ga.run(ml.Sphere(3), seed=1)
>>> r.best_cost < 0.05
True
>>> r2 = ga.run(lambda X: (X ** 2).sum(axis=1), seed=1)   # a Python cost, same numbers
>>> r2.best_cost == r.best_cost
True
)doc")
      .def_static(
          "binary",
          [](py::handle n_vars, py::handle bits, py::handle scale, const py::kwargs& kw) {
            const int n = to_int(n_vars, "n_vars");
            const int b = to_int(bits, "bits");
            require(n >= 1, "n_vars", "must be at least 1 (got " + fmt(n) + ")");
            VecX s = bound_arg(scale, "scale", n);
            return GeneticAlgorithm::binary(n, b, s, options_from_kwargs(ga_option_table(Coding::binary), kw));
          },
          py::arg("n_vars"), py::arg("bits"), py::arg("scale"),
          with_options_doc(R"doc(Binary-coded GA: ``n_vars`` substrings of ``bits`` bits; ``scale`` (scalar or
(n_vars,)) is the value of one magnitude step, so ``|x_i| <= (2**(bits-1) - 1) * scale_i``.

>>> import motionlab as ml
>>> ga = ml.GA.binary(2, 5, 0.5)
>>> ga.upper.tolist()
[7.5, 7.5]
)doc", specs_of(ga_option_table(Coding::binary))))
      .def_static(
          "real",
          [](py::handle lower, py::handle upper, const py::kwargs& kw) {
            VecX lo = to_vector(lower, "lower");
            VecX hi = bound_arg(upper, "upper", lo.size());
            return GeneticAlgorithm::real(lo, hi, options_from_kwargs(ga_option_table(Coding::real), kw));
          },
          py::arg("lower"), py::arg("upper"),
          with_options_doc(R"doc(Real-coded GA inside the box [lower, upper]; ``crossover`` is
``"blend"`` (BLX-alpha) unless set, ``"uniform"`` and ``"single_point"`` swap genes.

>>> import motionlab as ml
>>> ml.GA.real([0, 0], [1, 2], generations=10).dim
2
)doc", specs_of(ga_option_table(Coding::real))))
      .def(
          "run",
          [](const GeneticAlgorithm& ga, py::handle cost, py::object seed, bool vectorized) {
            bool native = false;
            auto obj = objective_arg(cost, ga.dim(), vectorized, native);
            const std::uint64_t s = seed.is_none() ? ga.options().seed : to_seed(seed, "seed");
            // run() is const and works in the calling thread's workspace, so
            // two Python threads may run one GA at once.
            if (native) return without_gil([&] { return ga.run(*obj, s); });
            return ga.run(*obj, s);
          },
          py::arg("cost"), py::arg("seed") = py::none(), py::arg("vectorized") = true,
          R"doc(Minimise ``cost``: an ``ml.Objective`` (native, fast) or a Python callable,
called with an (m, dim) array and returning m costs, or with
``vectorized=False`` called once per candidate with a (dim,) array and
returning a float. ``seed=None`` uses the ``seed`` option. Same seed, same
result, bit for bit.

>>> import motionlab as ml
>>> ga = ml.GA.real([-2, -2], [2, 2], generations=40)
>>> r = ga.run(lambda x: float((x ** 2).sum()), vectorized=False, seed=3)
>>> r.best_cost == ga.run(ml.Sphere(2), seed=3).best_cost
True
)doc")
      .def(
          "decode",
          [](const GeneticAlgorithm& ga, py::handle bits) {
            VecX v = to_vector(bits, "bits");
            std::vector<std::uint8_t> b(v.size());
            for (Eigen::Index i = 0; i < v.size(); ++i) {
              if (v[i] != 0.0 && v[i] != 1.0) throw py::value_error("bits: entries must be 0 or 1");
              b[i] = v[i] != 0.0;
            }
            return to_numpy(ga.decode(b));
          },
          py::arg("bits"),
          R"doc(Values of a binary chromosome (n_vars * bits entries, 0 or 1): per substring
the first bit is the sign (1 = negative), the rest the magnitude, MSB first.

>>> import motionlab as ml
>>> ga = ml.GA.binary(2, 4, [1.0, 0.5])
>>> ga.decode([0, 1, 0, 1,  1, 0, 1, 1]).tolist()   # +5 * 1.0, -3 * 0.5
[5.0, -1.5]
)doc")
      .def_property_readonly("dim", &GeneticAlgorithm::dim,
                             "Number of variables.\n\n>>> import motionlab as ml\n>>> "
                             "ml.GA.binary(3, 5, 1.0).dim\n3")
      .def_property_readonly(
          "coding",
          [](const GeneticAlgorithm& g) {
            return std::string(to_string(g.coding()));
          },
          "'binary' or 'real'.\n\n>>> import motionlab as ml\n>>> ml.GA.binary(1, 3, 1.0).coding\n'binary'")
      .def_property_readonly("bits", &GeneticAlgorithm::bits,
                             "Bits per variable (0 for real coding).\n\n>>> import motionlab as ml\n"
                             ">>> ml.GA.binary(1, 3, 1.0).bits\n3")
      .def_property_readonly(
          "lower", [](const GeneticAlgorithm& g) { return to_numpy(g.lower()); },
          "Lower bounds (for binary coding -max_abs).\n\n>>> import motionlab as ml\n>>> "
          "ml.GA.binary(1, 3, 1.0).lower.tolist()\n[-3.0]")
      .def_property_readonly(
          "upper", [](const GeneticAlgorithm& g) { return to_numpy(g.upper()); },
          "Upper bounds (for binary coding (2**(bits-1)-1)*scale).\n\n>>> import motionlab as ml\n"
          ">>> ml.GA.real([0], [2]).upper.tolist()\n[2.0]")
      .def_property_readonly(
          "scale", [](const GeneticAlgorithm& g) { return to_numpy(g.scale()); },
          "Value of one magnitude step per variable (binary coding; empty for real coding).\n\n"
          ">>> import motionlab as ml\n>>> ml.GA.binary(2, 3, [0.5, 2.0]).scale.tolist()\n[0.5, 2.0]")
      .def_property_readonly(
          "options",
          [](const GeneticAlgorithm& g) { return options_dict(ga_option_table(g.coding()), g.resolved_options()); },
          "The options as a dict (a copy, with the defaults resolved).\n\n>>> import motionlab as ml\n>>> "
          "ml.GA.real([0], [1], elites=2).options['elites']\n2\n>>> ml.GA.binary(2, 5, 1.0).options['mutation_prob']\n0.1")
      .def("__repr__", [](const GeneticAlgorithm& g) {
        std::ostringstream s;
        s << "GA(" << (g.coding() == Coding::binary ? "binary" : "real") << ", dim=" << g.dim();
        if (g.coding() == Coding::binary) s << ", bits=" << g.bits();
        s << ", population=" << g.options().population
          << ", generations=" << g.options().generations << ")";
        return s.str();
      });
}

MOTIONLAB_BIND(25, init_evolution)
