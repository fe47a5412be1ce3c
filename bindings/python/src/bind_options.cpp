// Python side of the core's option tables (options.hpp): value conversion,
// the docstring section, and motionlab._core._option_tables() for the tests
// that hold the docs, stubs and Octave help to the tables.
#include <cmath>
#include <deque>
#include <map>

#include "convert.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace py = pybind11;
using namespace motionlab;

namespace motionlab_py {

namespace {
std::map<std::string, std::vector<OptionSpec>>& tables() {
  static std::map<std::string, std::vector<OptionSpec>> t;
  return t;
}
}  // namespace

OptionValue option_value(const OptionSpec& spec, py::handle v) {
  PyObject* p = v.ptr();
  if (PyBool_Check(p)) return OptionValue{p == Py_True};
  // A seed is an integer in Python (docs/api.md, "Seeds"): a float, even a
  // whole one, is to_seed's error. Octave has no integers, so the table takes
  // whole doubles there; a fractional one gets the table's words in both.
  if (spec.kind == OptionKind::seed && !PyLong_Check(p) && !v.is_none()) {
    py::module_ np = py::module_::import("numpy");
    if (PyFloat_Check(p) || py::isinstance(v, np.attr("floating"))) {
      const double x = v.cast<double>();
      if (x == std::floor(x)) return OptionValue{to_seed(v, spec.name)};  // throws: a float
      return OptionValue{x};
    }
  }
  if (PyUnicode_Check(p)) return OptionValue{v.cast<std::string>()};
  // A seed is an int in Python (to_seed's rule): a whole float is refused
  // there; a fractional one gets the table's message, as in Octave.
  auto whole_float_seed = [&](double x) {
    if (spec.kind == OptionKind::seed && std::isfinite(x) && x == std::floor(x)) to_seed(v, spec.name);
  };
  if (PyFloat_Check(p)) {
    whole_float_seed(PyFloat_AsDouble(p));
    return OptionValue{PyFloat_AsDouble(p)};
  }
  if (PyLong_Check(p)) {
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(p, &overflow);
    if (overflow == 0) return OptionValue{static_cast<std::int64_t>(i)};
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(p);
      if (!PyErr_Occurred()) return OptionValue{static_cast<std::uint64_t>(u)};
      PyErr_Clear();
    }
    return OptionValue{PyLong_AsDouble(p)};  // beyond 64 bits: the table's range check words it
  }
  // numpy scalars and other number-likes: bool_, integers and floats.
  if (!v.is_none()) {
    py::module_ np = py::module_::import("numpy");
    if (py::isinstance(v, np.attr("bool_"))) return OptionValue{v.cast<bool>()};
    if (py::isinstance(v, np.attr("integer"))) return option_value(spec, py::reinterpret_borrow<py::object>(v).attr("__index__")());
    if (py::isinstance(v, np.attr("floating"))) {
      whole_float_seed(v.cast<double>());
      return OptionValue{v.cast<double>()};
    }
    if (spec.kind == OptionKind::seed) return OptionValue{to_seed(v, spec.name)};  // Generator, SeedSequence
  }
  option_type_error(spec, std::string(py::repr(v)));
}

py::object option_object(const OptionValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) return py::bool_(*b);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return py::int_(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return py::int_(*u);
  if (const auto* s = std::get_if<std::string>(&v)) return py::str(*s);
  return py::float_(std::get<double>(v));
}

void publish(const std::string& owner, std::vector<OptionSpec> specs) { tables()[owner] = std::move(specs); }

namespace {
std::string range_text(const OptionSpec& s) {
  const OptionRange& r = s.range;
  if (s.kind != OptionKind::integer && s.kind != OptionKind::real) return "";
  auto num = [](double x) { return option_text(OptionValue{x}); };
  const bool lo = !std::isinf(r.lo), hi = !std::isinf(r.hi);
  if (lo && hi) return std::string(r.lo_open ? "(" : "[") + num(r.lo) + ", " + num(r.hi) + (r.hi_open ? ")" : "]");
  if (lo) return std::string(r.lo_open ? "> " : ">= ") + num(r.lo);
  if (hi) return std::string(r.hi_open ? "< " : "<= ") + num(r.hi);
  return "";
}
}  // namespace

const char* with_options_doc(const std::string& doc, const std::vector<OptionSpec>& specs) {
  static std::deque<std::string> keep;  // pybind keeps the pointer
  // The section goes before the example, which ends a docstring.
  const std::size_t ex = doc.find("\n>>> ");
  std::string out = doc.substr(0, ex == std::string::npos ? doc.size() : ex + 1);
  out += "Options (keyword arguments; name=default, range):\n\n";
  for (const auto& s : specs) {
    if (!s.refused.empty()) continue;
    std::string d = s.default_text;
    for (char& c : d) if (c == '\'') c = '"';
    out += "- ``" + s.name + "=" + d + "``";
    const std::string r = range_text(s);
    if (!r.empty()) out += ", " + r;
    out += ": " + s.doc + "\n";
  }
  if (ex != std::string::npos) out += doc.substr(ex);
  keep.push_back(std::move(out));
  return keep.back().c_str();
}

}  // namespace motionlab_py

static void init_options(py::module_& m) {
  m.def(
      "_option_tables",
      [] {
        py::dict out;
        for (const auto& [owner, specs] : motionlab_py::tables()) {
          py::list rows;
          for (const auto& s : specs) {
            py::dict r;
            r["name"] = s.name;
            r["kind"] = to_string(s.kind);
            r["doc"] = s.doc;
            r["default"] = s.default_text;
            r["optional"] = s.optional;
            r["lo"] = s.range.lo;
            r["hi"] = s.range.hi;
            r["lo_open"] = s.range.lo_open;
            r["hi_open"] = s.range.hi_open;
            r["choices"] = s.choices;
            r["refused"] = s.refused;
            rows.append(r);
          }
          out[owner.c_str()] = rows;
        }
        return out;
      },
      "The core's option tables by owner (``'COA'``, ``'GA.real'`` ...): one dict per option\n"
      "with its name, kind, default, range, doc and, for a sibling's option, why it is refused.\n\n"
      ">>> import motionlab as ml\n>>> ml._core._option_tables()['MCOA'][0]['name']\n'population'");
}

MOTIONLAB_BIND(1, init_options)
