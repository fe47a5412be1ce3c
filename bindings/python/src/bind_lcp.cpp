// Python bindings of the LCP solvers (lcp.hpp).
#include <sstream>

#include "convert.hpp"
#include "motionlab/lcp.hpp"
#include "nogil.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

void problem_args(py::handle M_, py::handle q_, MatX& M, VecX& q) {
  M = to_matrix(M_, "M");
  q = to_vector(q_, "q");
}

// Lemke on a NumPy matrix read in place (float64 in C order: no copy; other
// inputs are converted once by as_array), with one workspace per thread so
// that repeated calls allocate nothing of size n^2. Problems above kKeepMax
// get a workspace of their own: one big call should not leave a thread
// holding megabytes.
LcpResult lemke_in_place(py::handle M_, py::handle q_, int max_pivots) {
  constexpr py::ssize_t kKeepMax = 512;
  auto a = as_array(M_, "M");
  if (a.ndim() != 2)
    throw py::value_error("M: expected a 2-D array of shape (m, n), got " + std::to_string(a.ndim()) + "-D");
  const Eigen::Map<const RowMat> M(a.data(), a.shape(0), a.shape(1));
  const VecX q = to_vector(q_, "q", -1, false);  // checked for finite values after M, by the solver
  return without_gil([&] {
    LcpResult r;
    if (a.shape(0) > kKeepMax) {
      LemkeSolver own;
      own.solve_row_major(M, q, r, max_pivots);
    } else {
      thread_local LemkeSolver solver;
      solver.solve_row_major(M, q, r, max_pivots);
    }
    return r;
  });
}

std::string lcp_repr(const LcpResult& r) {
  std::ostringstream o;
  o.precision(6);
  o << "LcpResult(status=" << to_string(r.status) << ", n=" << r.z.size() << ", pivots=" << r.pivots
    << ", residual=" << r.residual << ", complementarity=" << r.complementarity << ")";
  return o.str();
}

}  // namespace

static void init_lcp(py::module_& m) {
  const auto& lemke_table = lcp_lemke_option_table();
  const auto& pgs_table = lcp_pgs_option_table();
  publish("lcp_lemke", specs_of(lemke_table));
  publish("lcp_pgs", specs_of(pgs_table));
  py::enum_<LCPStatus>(m, "LCPStatus",
                       "Outcome of an LCP solver: ``solved``, ``ray_termination`` (Lemke found no\n"
                       "solution, e.g. the problem is infeasible), ``max_iterations`` (budget used\n"
                       "up), ``no_solution`` (enumeration proved there is none).\n\n"
                       ">>> import motionlab as ml\n"
                       ">>> ml.LCPStatus.solved.name\n"
                       "'solved'")
      .value("solved", LCPStatus::solved)
      .value("ray_termination", LCPStatus::ray_termination)
      .value("max_iterations", LCPStatus::max_iterations)
      .value("no_solution", LCPStatus::no_solution);

  py::class_<LcpResult>(m, "LcpResult", R"doc(
Result of ``lcp_lemke``, ``lcp_pgs`` or ``lcp_enum`` for ``w = M z + q``:
``z`` and ``w`` (recomputed from ``z``), ``status`` (``LCPStatus``),
``pivots`` (Lemke pivots, PGS sweeps or enumerated index sets; also available
as ``iterations``), ``residual`` = max |min(z, w)| and
``complementarity`` = |z . w|.

>>> import motionlab as ml
>>> r = ml.lcp_lemke([[2, 1], [1, 2]], [-5, -6])
>>> r.status.name, r.z.round(6).tolist(), bool(abs(r.w).max() < 1e-12)
('solved', [1.333333, 2.333333], True)
)doc")
      .def_property_readonly("z", [](const LcpResult& r) { return to_numpy(r.z); },
                             "The solution z >= 0.\n\n>>> ml.lcp_lemke([[1.0]], [-2]).z.tolist()\n[2.0]")
      .def_property_readonly("w", [](const LcpResult& r) { return to_numpy(r.w); },
                             "w = M z + q.\n\n>>> ml.lcp_lemke([[1.0]], [3]).w.tolist()\n[3.0]")
      .def_readonly("status", &LcpResult::status,
                    "An ``LCPStatus``.\n\n>>> ml.lcp_lemke([[-1.0]], [-1]).status.name\n'ray_termination'")
      .def_readonly("pivots", &LcpResult::pivots,
                    "Lemke: pivots, counting the one that brings the artificial variable in;\n"
                    "PGS: sweeps; enumeration: index sets tried.\n\n"
                    ">>> ml.lcp_lemke([[1.0]], [5]).pivots\n0")
      .def_readonly("iterations", &LcpResult::pivots,
                    "Same as ``pivots`` (the natural word for PGS).\n\n"
                    ">>> ml.lcp_pgs([[1.0]], [-1]).iterations\n1")
      .def_readonly("residual", &LcpResult::residual,
                    "max_i |min(z_i, w_i)|.\n\n>>> ml.lcp_lemke([[2.0]], [-1]).residual\n0.0")
      .def_readonly("complementarity", &LcpResult::complementarity,
                    "|z . w|.\n\n>>> ml.lcp_lemke([[2.0]], [-1]).complementarity\n0.0")
      .def("__repr__", &lcp_repr);

  m.def(
      "lcp_lemke",
      [](py::handle M_, py::handle q_, py::handle max_pivots, const py::kwargs& kw) {
        const auto& t = lcp_lemke_option_table();
        LemkeOptions o;
        set_option(t, o, "max_pivots", max_pivots);
        o = options_from_kwargs(t, kw, o);  // any other name is the table's unknown-option error
        return lemke_in_place(M_, q_, o.max_pivots);
      },
      py::arg("M"), py::arg("q"), option_arg(lemke_table, "max_pivots"), with_options_doc(R"doc(
Lemke's complementary pivoting for ``z >= 0, w = M z + q >= 0, z . w = 0``,
with the covering vector of ones and the lexicographic ratio test (no
cycling). ``q >= 0`` returns ``z = 0`` without pivoting. Ends ``solved``,
``ray_termination`` (no solution found: for a PSD ``M`` the problem is then
infeasible) or ``max_iterations``.

>>> import motionlab as ml
>>> r = ml.lcp_lemke([[1, 2, 0], [0, 1, 2], [2, 0, 1]], [-1, -1, -1])
>>> r.status.name, r.z.round(12).tolist()
('solved', [0.333333333333, 0.333333333333, 0.333333333333])
)doc", specs_of(lemke_table)));

  m.def(
      "lcp_pgs",
      [](py::handle M_, py::handle q_, py::handle omega, py::handle tol, py::handle max_iterations,
         py::handle max_iter, const py::kwargs& kw) {
        const auto& t = lcp_pgs_option_table();
        PgsOptions o;
        set_option(t, o, "omega", omega);
        set_option(t, o, "tol", tol);
        set_option(t, o, "max_iterations", deprecated_max_iter(max_iter) ? max_iter : max_iterations);
        o = options_from_kwargs(t, kw, o);  // any other name is the table's unknown-option error
        MatX M;
        VecX q;
        problem_args(M_, q_, M, q);
        return without_gil([&] { return lcp_pgs(M, q, o); });
      },
      py::arg("M"), py::arg("q"), option_arg(pgs_table, "omega"), option_arg(pgs_table, "tol"),
      option_arg(pgs_table, "max_iterations"), py::kw_only(), py::arg("max_iter") = py::none(), with_options_doc(R"doc(
Projected Gauss-Seidel with over-relaxation ``omega`` in (0, 2): sweeps
``z_i <- max(0, z_i - omega (M z + q)_i / M_ii)`` until
``max |min(z, w)| <= tol``. Meant for symmetric positive semidefinite ``M``
with a positive diagonal (a zero diagonal raises ``ValueError``).
At most ``max_iterations`` sweeps (``max_iter``: its deprecated spelling).

>>> import motionlab as ml
>>> r = ml.lcp_pgs([[2, 1], [1, 2]], [-5, -6], tol=1e-12)
>>> r.status.name, r.z.round(6).tolist(), r.iterations > 1
('solved', [1.333333, 2.333333], True)
)doc", specs_of(pgs_table)));

  m.def(
      "lcp_enum",
      [](py::handle M_, py::handle q_) {
        MatX M;
        VecX q;
        problem_args(M_, q_, M, q);
        return without_gil([&] { return lcp_enum(M, q); });
      },
      py::arg("M"), py::arg("q"), R"doc(
Solves the LCP by trying the complementary index sets (which z_i may be
positive) by increasing size; exact but 2^n work, so n <= 12. Returns the
first solution, or status ``no_solution``.

>>> import motionlab as ml
>>> r = ml.lcp_enum([[1, -1], [-1, 1]], [-1, -1])
>>> r.status.name
'no_solution'
>>> ml.lcp_enum([[2, 1], [1, 2]], [1, -4]).z.tolist()
[0.0, 2.0]
)doc");
}

MOTIONLAB_BIND(91, init_lcp)
