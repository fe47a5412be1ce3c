// Python bindings of the Mamdani fuzzy engine (fuzzy.hpp).
#include <cmath>
#include <sstream>

#include "convert.hpp"
#include "motionlab/fuzzy.hpp"
#include "nogil.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;
using namespace motionlab_py;

namespace {

Defuzzifier defuzz_arg(const FuzzySystem& f, py::handle d) {
  if (d.is_none()) return f.defuzzifier();
  if (!py::isinstance<py::str>(d)) throw py::value_error("defuzzifier: must be a string such as 'centre_of_sets' or 'centroid'");
  return defuzzifier_from_string(d.cast<std::string>());
}

std::string str_arg(py::handle o, const char* name) {
  if (!py::isinstance<py::str>(o)) throw py::value_error(std::string(name) + ": must be a string");
  return o.cast<std::string>();
}

// A dict {input: value} -> {output: value}; an (n_inputs,) array -> (n_outputs,);
// an (m, n_inputs) array -> (m, n_outputs). NaN/inf are left to the core,
// whose message names the input variable.
py::object evaluate_py(FuzzySystem& f, py::handle inputs, py::handle dobj) {
  const Defuzzifier d = defuzz_arg(f, dobj);
  const int ni = f.num_inputs(), no = f.num_outputs();
  if (py::isinstance<py::dict>(inputs)) {
    auto dict = py::reinterpret_borrow<py::dict>(inputs);
    std::vector<double> in(ni), out(no);
    std::vector<bool> seen(ni, false);
    for (auto kv : dict) {
      const std::string key = py::isinstance<py::str>(kv.first) ? kv.first.cast<std::string>() : "";
      const int i = f.input_index(key);
      if (i < 0) throw py::value_error("inputs: unknown input variable '" + py::str(kv.first).cast<std::string>() + "'");
      in[i] = to_scalar(kv.second, f.inputs()[i].name.c_str(), false);
      seen[i] = true;
    }
    for (int i = 0; i < ni; ++i)
      if (!seen[i]) throw py::value_error("inputs: missing a value for '" + f.inputs()[i].name + "'");
    f.evaluate(in.data(), out.data(), d);
    py::dict res;
    for (int j = 0; j < no; ++j) res[py::str(f.outputs()[j].name)] = out[j];
    return std::move(res);
  }
  auto a = as_array(inputs, "inputs");
  if (a.ndim() == 1 || a.ndim() == 0) {
    if (a.size() != ni)
      throw py::value_error("inputs: expected " + std::to_string(ni) + " values, got " + std::to_string(a.size()));
    py::array_t<double> out(no);
    f.evaluate(a.data(), out.mutable_data(), d);
    return std::move(out);
  }
  if (a.ndim() != 2 || a.shape(1) != ni)
    throw py::value_error("inputs: expected a dict, a (" + std::to_string(ni) + ",) array or an (m, " +
                          std::to_string(ni) + ") array");
  const Eigen::Index m = a.shape(0);
  py::array_t<double> out({m, static_cast<Eigen::Index>(no)});
  const double* X = a.data();
  double* Y = out.mutable_data();
  {
    // A scratch of this thread's own (other threads may evaluate f
    // meanwhile), kept for the thread's next batch: it is resized only when
    // the thread moves on to a system of another layout.
    static thread_local FuzzyScratch scratch;
    ReleaseGil nogil;
    f.evaluate_batch(X, m, ni, 1, Y, no, 1, d, scratch);
  }
  // The system's own state (activations, ...) describes the last row, set
  // while holding the GIL so that it never races another call.
  if (m > 0) f.evaluate(X + (m - 1) * ni, Y + (m - 1) * no, d);
  return std::move(out);
}

py::list names(const std::vector<FuzzyVariable>& vs) {
  py::list l;
  for (const auto& v : vs) l.append(v.name);
  return l;
}

py::list terms_py(const FuzzySystem& f, const std::string& var) {
  const FuzzyVariable& v = f.variable(var);
  py::list l;
  for (const auto& t : v.terms) {
    const int n = t.kind == TermKind::discrete ? static_cast<int>(t.xy.size()) : t.num_params();
    py::tuple p(n);
    for (int i = 0; i < n; ++i) p[i] = t.kind == TermKind::discrete ? t.xy[i] : t.p[i];
    l.append(py::make_tuple(t.name, to_string(t.kind), p));
  }
  return l;
}

std::string system_repr(const FuzzySystem& f) {
  std::ostringstream s;
  s << "FuzzySystem(name='" << f.name() << "', inputs=[";
  for (int i = 0; i < f.num_inputs(); ++i) s << (i ? ", " : "") << f.inputs()[i].name;
  s << "], outputs=[";
  for (int i = 0; i < f.num_outputs(); ++i) s << (i ? ", " : "") << f.outputs()[i].name;
  s << "], rules=" << f.num_rules() << ", defuzzifier=" << to_string(f.defuzzifier()) << ")";
  return s.str();
}

}  // namespace

static void init_fuzzy(py::module_& m) {
  py::class_<FuzzySystem>(m, "FuzzySystem", R"doc(
A Mamdani fuzzy inference system: input and output variables with universes
``[lo, hi]``, terms (``"triangle"`` (l, c, r), ``"trapezoid"`` (a, b, c, d),
``"left_shoulder"`` (peak, zero), ``"right_shoulder"`` (zero, peak); shoulders
also take the three-number form (l, c, r)), and rules written as text::

    if side is left and apf is big then correction is BN

with ``and`` (min), ``or`` (max), ``not`` (1 - x, before a proposition or a
parenthesised group, or as ``x is not t``), parentheses, several consequents
joined by ``and`` and an optional weight ``with 0.5``. A rule's activation
clips its output terms (min), the clipped terms are combined by max, and the
result is defuzzified by ``"centre_of_sets"`` (the strength-weighted mean of
the term centres, each term's strength being the largest activation naming
it; the paper's method) or ``"centroid"`` (the exact centroid of the
piecewise-linear aggregated set, computed from its breakpoints).

Inputs outside a universe are clamped to it. When no rule fires, an output
takes its ``default`` (0 unless given) and ``fired`` is False for it. Several
threads may evaluate one system at once (the batch form runs without the
GIL, in a working buffer of its own); ``activations`` and the other state
describe the last evaluation of whichever thread finished last.

>>> import motionlab as ml
>>> f = ml.FuzzySystem("tipper")
>>> f.add_input("service", 0, 10)
>>> f.add_term("service", "poor", "left_shoulder", (0, 5))
>>> f.add_term("service", "good", "right_shoulder", (5, 10))
>>> f.add_output("tip", 0, 30)
>>> f.add_term("tip", "low", "triangle", (0, 5, 10))
>>> f.add_term("tip", "high", "triangle", (20, 25, 30))
>>> f.add_rules("if service is poor then tip is low\nif service is good then tip is high")
>>> f.evaluate({"service": 7.5})          # good = 0.5 only -> centre of 'high'
{'tip': 25.0}
>>> f.evaluate([[0.0], [7.5]], defuzzifier="centroid").round(6).tolist()
[[5.0], [25.0]]
)doc")
      .def(py::init([](py::handle name) { return FuzzySystem(str_arg(name, "name")); }), py::arg("name") = "fuzzy")
      .def(
          "add_input",
          [](FuzzySystem& f, py::handle name, py::handle lo, py::handle hi) {
            f.add_input(str_arg(name, "name"), to_scalar(lo, "lo"), to_scalar(hi, "hi"));
          },
          py::arg("name"), py::arg("lo"), py::arg("hi"), R"doc(
Adds an input variable with universe [lo, hi].

>>> f = ml.FuzzySystem(); f.add_input("speed", 0, 2); f.inputs
['speed']
)doc")
      .def(
          "add_output",
          [](FuzzySystem& f, py::handle name, py::handle lo, py::handle hi, py::handle dflt) {
            f.add_output(str_arg(name, "name"), to_scalar(lo, "lo"), to_scalar(hi, "hi"), to_scalar(dflt, "default"));
          },
          py::arg("name"), py::arg("lo"), py::arg("hi"), py::arg("default") = 0.0, R"doc(
Adds an output variable with universe [lo, hi]; ``default`` is its value
when no rule fires.

>>> f = ml.FuzzySystem(); f.add_output("turn", -1, 1, default=0.0); f.outputs
['turn']
)doc")
      .def(
          "add_term",
          [](FuzzySystem& f, py::handle var, py::handle name, py::handle kind, py::handle params) {
            const TermKind k = term_kind_from_string(str_arg(kind, "kind"));
            const Eigen::VectorXd p = to_vector(params, "params");
            f.add_term(str_arg(var, "variable"), str_arg(name, "name"), k,
                       std::vector<double>(p.data(), p.data() + p.size()));
          },
          py::arg("variable"), py::arg("name"), py::arg("kind"), py::arg("params"), R"doc(
Adds a term to a variable. ``kind``: "triangle" (l, c, r), "trapezoid"
(a, b, c, d), "left_shoulder" (peak, zero) or "right_shoulder" (zero, peak);
a shoulder also accepts (l, c, r) like the tables of docs/models/p000.md.

>>> f = ml.FuzzySystem(); f.add_input("apf", 0, 1)
>>> f.add_term("apf", "big", "right_shoulder", (0.7, 1, 1))
>>> f.terms("apf")
[('big', 'right_shoulder', (0.7, 1.0))]
)doc")
      .def(
          "add_rules", [](FuzzySystem& f, py::handle text) { f.add_rules(str_arg(text, "rules")); },
          py::arg("text"), R"doc(
Parses rules, one per line (``#`` comments and blank lines are skipped).
Errors (unknown variable or term, missing ``then``, a bad token) raise
ValueError starting with ``rules: line <k>:``; then no rule is added.

>>> f = ml.fuzzy_correction_unit()
>>> try:
...     f.add_rules("if apf is huge then correction is Z")
... except ValueError as e:
...     print(e)
rules: line 1: unknown term 'huge' of variable 'apf' (its terms: zero, small, med, medbig, big)
)doc")
      .def_static(
          "from_fll", [](py::handle text) { return FuzzySystem::from_fll(str_arg(text, "fll")); }, py::arg("text"),
          R"doc(
Builds a system from fuzzylite's FLL text as fuzzylite writes it: all
its Mamdani term kinds (with heights), hedges, t-/s-norms, the General
activation, Centroid, Bisector, Mean/Smallest/LargestOfMaximum
[resolution], WeightedAverage/WeightedSum over Constant terms,
``default: nan``, lock-range and lock-previous; a system that uses more
than the engine's own features is evaluated with fuzzylite's semantics
(sampled integrals at the file's resolution, 1000 by default, except an
exact centroid for piecewise-linear Min/Max outputs). What is not
read raises ValueError starting with ``fll: line <k>:`` and naming it.

>>> f = ml.fuzzy_correction_unit()
>>> g = ml.FuzzySystem.from_fll(f.to_fll())
>>> x = {"side": -1, "apf": 0.3, "error": 0.5}
>>> g.evaluate(x) == f.evaluate(x), g.to_fll() == f.to_fll()
(True, True)
)doc")
      .def("to_fll", &FuzzySystem::to_fll, R"doc(
The system as FLL text that fuzzylite evaluates the same way; shoulders
are written as Ramp terms, numbers in their shortest exact form, so
``from_fll(to_fll())`` gives the same system. The centre of sets is
written as fuzzylite's WeightedAverage over Constant terms at the term
centres, each followed by a ``# motionlab:`` comment with its shape
(fuzzylite skips comments; ``from_fll`` reads the shape back).

>>> print(ml.fuzzy_correction_unit().to_fll().splitlines()[5])
  term: left Ramp 0 -1
)doc")
      .def("evaluate", &evaluate_py, py::arg("inputs"), py::arg("defuzzifier") = py::none(), R"doc(
Evaluates the system. ``inputs``: a dict {input: value} (returns a dict
{output: value}), an (n_inputs,) array (returns (n_outputs,)) or an
(m, n_inputs) array, one evaluation per row (returns (m, n_outputs), in C++
without the GIL). ``defuzzifier``: "centre_of_sets" or "centroid" (also
"bisector", "mean_of_maximum", "smallest_of_maximum", "largest_of_maximum",
"weighted_sum", sampled as fuzzylite does); None uses the system's
``defuzzifier`` (each output's own, for an FLL file that gives outputs
different ones). After the call ``activations``, ``degrees``,
``strengths`` and ``fired`` describe the last evaluation.

>>> f = ml.fuzzy_correction_unit()
>>> round(f.evaluate({"side": 1, "apf": 0.8, "error": 0.5})["correction"], 12)
0.85
>>> f.evaluate([[1, 0.8, 0.5], [0, 0.5, 0.5]]).round(12).tolist()
[[0.85], [0.0]]
)doc")
      .def(
          "membership",
          [](const FuzzySystem& f, py::handle var, py::handle term, py::handle x) -> py::object {
            const std::string v = str_arg(var, "variable"), t = str_arg(term, "term");
            auto a = as_array(x, "x");
            if (a.ndim() == 0) return py::float_(f.membership(v, t, *a.data()));
            f.membership(v, t, 0.0);  // validates the names even for an empty x
            const FuzzyTerm& ft = f.variable(v).terms[f.variable(v).term_index(t)];
            py::array_t<double> out(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
            const double* in = a.data();
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < a.size(); ++i) {
              if (!std::isfinite(in[i])) throw py::value_error("x: must contain only finite values (found NaN or inf)");
              o[i] = ft.membership(in[i]);
            }
            return std::move(out);
          },
          py::arg("variable"), py::arg("term"), py::arg("x"), R"doc(
Membership degree of ``term`` of ``variable`` at x (a number or an array of
any shape; no clamping to the universe).

>>> f = ml.fuzzy_correction_unit()
>>> f.membership("apf", "med", [0.2, 0.325, 0.45, 0.7]).tolist()
[0.0, 0.5, 1.0, 0.0]
)doc")
      .def("terms", &terms_py, py::arg("variable"), R"doc(
The terms of a variable as (name, kind, params) tuples.

>>> ml.fuzzy_correction_unit().terms("side")
[('left', 'left_shoulder', (-1.0, 0.0)), ('right', 'right_shoulder', (0.0, 1.0))]
)doc")
      .def(
          "universe",
          [](const FuzzySystem& f, py::handle var) {
            const FuzzyVariable& v = f.variable(str_arg(var, "variable"));
            return py::make_tuple(v.lo, v.hi);
          },
          py::arg("variable"), R"doc(
The universe (lo, hi) of a variable.

>>> ml.fuzzy_correction_unit().universe("correction")
(-1.0, 1.0)
)doc")
      .def_property_readonly("name", &FuzzySystem::name, "Name of the system (FLL 'Engine').\n\n"
                                                          ">>> ml.fuzzy_correction_unit().name\n'correction_unit'")
      .def_property(
          "defuzzifier", [](const FuzzySystem& f) { return std::string(to_string(f.defuzzifier())); },
          [](FuzzySystem& f, py::handle d) { f.set_defuzzifier(defuzzifier_from_string(str_arg(d, "defuzzifier"))); },
          "Default defuzzifier of ``evaluate`` (also written to FLL).\n\n"
          ">>> ml.fuzzy_correction_unit().defuzzifier\n'centre_of_sets'")
      .def_property_readonly(
          "inputs", [](const FuzzySystem& f) { return names(f.inputs()); },
          "Input variable names in evaluation order.\n\n>>> ml.fuzzy_correction_unit().inputs\n['side', 'apf', 'error']")
      .def_property_readonly(
          "outputs", [](const FuzzySystem& f) { return names(f.outputs()); },
          "Output variable names.\n\n>>> ml.fuzzy_correction_unit().outputs\n['correction']")
      .def_property_readonly(
          "rules",
          [](const FuzzySystem& f) {
            py::list l;
            for (const auto& r : f.rules()) l.append(r.text);
            return l;
          },
          "The rules as text, in order.\n\n>>> ml.fuzzy_correction_unit().rules[3]\n"
          "'if side is left and apf is big then correction is BN'")
      .def_property_readonly(
          "activations",
          [](const FuzzySystem& f) {
            const auto& a = f.activations();
            return to_numpy(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(a.data(), a.size())));
          },
          R"doc(
Activation of every rule (weight times the degree of its condition) in the
last evaluation, in rule order.

>>> f = ml.fuzzy_correction_unit()
>>> _ = f.evaluate({"side": -1, "apf": 0.3, "error": 0.5})
>>> f.activations.round(12).tolist()
[0.5, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
)doc")
      .def_property_readonly(
          "degrees",
          [](const FuzzySystem& f) {
            py::dict d;
            for (int i = 0; i < f.num_inputs(); ++i) {
              py::dict t;
              for (size_t k = 0; k < f.inputs()[i].terms.size(); ++k)
                t[py::str(f.inputs()[i].terms[k].name)] = f.degree(i, static_cast<int>(k));
              d[py::str(f.inputs()[i].name)] = t;
            }
            return d;
          },
          R"doc(
Membership degree of every input term in the last evaluation (inputs
clamped to their universes): {input: {term: degree}}.

>>> f = ml.fuzzy_correction_unit()
>>> _ = f.evaluate({"side": -0.5, "apf": 0.45, "error": 0.01})
>>> f.degrees["side"]
{'left': 0.5, 'right': 0.0}
)doc")
      .def_property_readonly(
          "strengths",
          [](const FuzzySystem& f) {
            py::dict d;
            for (int o = 0; o < f.num_outputs(); ++o) {
              py::dict t;
              for (size_t k = 0; k < f.outputs()[o].terms.size(); ++k)
                t[py::str(f.outputs()[o].terms[k].name)] = f.strength(o, static_cast<int>(k));
              d[py::str(f.outputs()[o].name)] = t;
            }
            return d;
          },
          R"doc(
Strength of every output term in the last evaluation (the largest
activation of the rules naming it): {output: {term: strength}}.

>>> f = ml.fuzzy_correction_unit()
>>> _ = f.evaluate({"side": -0.5, "apf": 0.45, "error": 0.01})
>>> {t: s for t, s in f.strengths["correction"].items() if s > 0}
{'MN': 0.5, 'Z': 0.5}
)doc")
      .def_property_readonly(
          "fired",
          [](const FuzzySystem& f) {
            py::dict d;
            for (int o = 0; o < f.num_outputs(); ++o) d[py::str(f.outputs()[o].name)] = f.fired(o);
            return d;
          },
          R"doc(
Whether some rule fired for each output in the last evaluation (if not, the
output took its default).

>>> f = ml.fuzzy_correction_unit()
>>> f.evaluate({"side": 0, "apf": 0.5, "error": 0.5}), f.fired
({'correction': 0.0}, {'correction': False})
)doc")
      .def("__copy__", [](const FuzzySystem& f) { return FuzzySystem(f); })
      .def("__deepcopy__", [](const FuzzySystem& f, py::dict) { return FuzzySystem(f); }, py::arg("memo"))
      .def("__repr__", &system_repr);

  m.def("fuzzy_correction_unit", &correction_unit, R"doc(
The fuzzy correction unit of docs/models/p000.md (one per joint in the fuzzy-GA
planner). Inputs: ``side`` in [-1, 1] (terms left, right: shoulders meeting
at 0), ``apf`` in [0, 1] (zero, small, med, medbig, big), ``error`` in [0, 1]
(zero, nonzero). Output ``correction`` in [-1, 1], in units of the largest
joint step: nine terms BN MBN MN SN Z SP MP MBP BP centred at -1, -0.75, ...,
1 with half-width 0.25. Ten rules; centre-of-sets defuzzification.

>>> f = ml.fuzzy_correction_unit()
>>> len(f.rules), f.rules[0]
(10, 'if side is left and apf is small then correction is SN')
>>> round(f.evaluate({"side": -1, "apf": 0.3, "error": 0.5})["correction"], 6)
-0.361111
)doc");
}

MOTIONLAB_BIND(27, init_fuzzy)
