// Conversions at the Python boundary: any array-like -> Eigen (float64),
// validated once, with errors that name the argument.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "motionlab/common.hpp"
#include "motionlab/geometry.hpp"

namespace motionlab_py {
namespace py = pybind11;

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Converts obj to a float64 array; raises ValueError naming `name` when it
// cannot be converted (e.g. strings, ragged lists).
inline py::array_t<double, py::array::c_style | py::array::forcecast> as_array(py::handle obj,
                                                                                const char* name) {
  if (obj.is_none()) throw py::value_error(std::string(name) + ": must be an array, got None");
  // numpy's own conversion first, so that what a float cast would hide is
  // refused: complex (the imaginary part would be dropped), strings, objects.
  auto raw = py::array::ensure(obj);
  if (!raw) throw py::value_error(std::string(name) + ": could not be converted to a float array");
  const char kind = raw.dtype().kind();
  if (kind == 'c') throw py::value_error(std::string(name) + ": complex values are not accepted");
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw py::value_error(std::string(name) + ": could not be converted to a float array");
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
  if (!a) throw py::value_error(std::string(name) + ": could not be converted to a float array");
  return a;
}

// A 1-D vector. `n` < 0: any length. Scalars are accepted as length-1.
inline Eigen::VectorXd to_vector(py::handle obj, const char* name, Eigen::Index n = -1,
                                 bool finite = true) {
  auto a = as_array(obj, name);
  if (a.ndim() > 1) {
    // accept (k,1) or (1,k)
    if (!(a.ndim() == 2 && (a.shape(0) == 1 || a.shape(1) == 1)))
      throw py::value_error(std::string(name) + ": expected a 1-D array");
  }
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
  if (n >= 0) motionlab::require_size(v, n, name);
  if (finite) motionlab::require_finite(v, name);
  return v;
}

// A 2-D matrix of shape (rows, cols); negative means any. A 1-D input of
// length cols is read as one row when rows is "any" or 1.
inline Eigen::MatrixXd to_matrix(py::handle obj, const char* name, Eigen::Index rows = -1,
                                 Eigen::Index cols = -1, bool finite = true) {
  auto a = as_array(obj, name);
  Eigen::MatrixXd m;
  if (a.ndim() == 2) {
    m = Eigen::Map<const RowMat>(a.data(), a.shape(0), a.shape(1));
  } else if (a.ndim() == 1 && cols >= 0 && a.shape(0) == cols && (rows < 0 || rows == 1)) {
    m = Eigen::Map<const RowMat>(a.data(), 1, cols);
  } else {
    throw py::value_error(std::string(name) + ": expected a 2-D array of shape (" +
                          (rows >= 0 ? std::to_string(rows) : std::string("m")) + ", " +
                          (cols >= 0 ? std::to_string(cols) : std::string("n")) + "), got " +
                          std::to_string(a.ndim()) + "-D");
  }
  motionlab::require_shape(m, rows, cols, name);
  if (finite) motionlab::require_finite(m, name);
  return m;
}

// An integer argument (Python int or anything with __index__; bools and
// floats are refused so that a typo like seed=1.5 is not silently truncated).
inline long long to_integer(py::handle obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj)) throw py::value_error(name + ": expected an integer, got a bool");
  PyObject* v = PyNumber_Index(obj.ptr());
  if (v == nullptr) {
    PyErr_Clear();
    throw py::value_error(name + ": expected an integer");
  }
  auto i = py::reinterpret_steal<py::int_>(v);
  int overflow = 0;
  const long long out = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (overflow != 0) throw py::value_error(name + ": out of range");
  return out;
}

inline int to_int(py::handle obj, const std::string& name) {
  const long long v = to_integer(obj, name);
  if (v < -2147483647LL || v > 2147483647LL) throw py::value_error(name + ": out of range");
  return static_cast<int>(v);
}

// A seed. The one rule for every binding that takes one (docs/api.md,
// "Seeds"): a non-negative int below 2**64 is used as is; a
// numpy.random.Generator gives int(gen.integers(0, 2**63)), drawn once (the
// generator advances, so the same generator state gives the same seed); a
// numpy.random.SeedSequence gives seq.generate_state(1, numpy.uint64)[0]
// (the sequence is not changed). Bools, floats and negative numbers are
// errors naming the argument.
inline std::uint64_t to_seed(py::handle obj, const std::string& name = "seed") {
  if (obj.is_none()) throw py::value_error(name + ": expected an integer, numpy.random.Generator or SeedSequence, got None");
  if (py::isinstance<py::bool_>(obj)) throw py::value_error(name + ": expected an integer, got a bool");
  if (py::isinstance<py::float_>(obj))
    throw py::value_error(name + ": expected an integer, got a float (" + std::string(py::repr(obj)) + ")");
  // numpy is imported only when the value is not a plain int.
  if (!PyLong_Check(obj.ptr())) {
    py::module_ np = py::module_::import("numpy");
    py::module_ npr = py::module_::import("numpy.random");
    if (py::isinstance(obj, np.attr("bool_")))
      throw py::value_error(name + ": expected an integer, got a bool");
    if (py::isinstance(obj, np.attr("floating")))
      throw py::value_error(name + ": expected an integer, got a float (" + std::string(py::repr(obj)) + ")");
    if (py::isinstance(obj, npr.attr("Generator"))) {
      py::object v = obj.attr("integers")(0, py::int_(1ULL << 63));
      return static_cast<std::uint64_t>(py::int_(v).cast<unsigned long long>());
    }
    if (py::isinstance(obj, npr.attr("SeedSequence"))) {
      py::object st = obj.attr("generate_state")(1, np.attr("uint64"));
      return static_cast<std::uint64_t>(py::int_(st[py::int_(0)]).cast<unsigned long long>());
    }
  }
  PyObject* v = PyNumber_Index(obj.ptr());
  if (v == nullptr) {
    PyErr_Clear();
    throw py::value_error(name + ": expected an integer, numpy.random.Generator or SeedSequence, got " +
                          std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  auto i = py::reinterpret_steal<py::int_>(v);
  if (PyObject_RichCompareBool(i.ptr(), py::int_(0).ptr(), Py_LT) == 1)
    throw py::value_error(name + ": must be a non-negative integer (got " + std::string(py::repr(i)) + ")");
  const unsigned long long out = PyLong_AsUnsignedLongLong(i.ptr());
  if (out == static_cast<unsigned long long>(-1) && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(name + ": must be below 2**64");
  }
  return static_cast<std::uint64_t>(out);
}

// A seed parameter typed in a binding's signature: converted by to_seed, so a
// lambda can take `Seed seed` where it took `std::uint64_t seed`.
struct Seed {
  std::uint64_t value = 0;
  operator std::uint64_t() const { return value; }  // NOLINT: implicit on purpose
};

// `max_iter` is the deprecated spelling of `max_iterations` (one keyword name
// across the API; the alias stays for one release, keyword-only, default
// None). True when it was given: a DeprecationWarning is issued and the
// caller uses its value instead of max_iterations.
inline bool deprecated_max_iter(py::handle max_iter) {
  if (max_iter.is_none()) return false;
  if (PyErr_WarnEx(PyExc_DeprecationWarning,
                   "max_iter is deprecated and will be removed in the next release: use max_iterations", 1) != 0)
    throw py::error_already_set();
  return true;
}

// Points given as one (2,) point or an (m, 2) array. Returns true for a single
// point, so callers can answer with a scalar instead of a length-1 array.
inline bool to_points(py::handle obj, const char* name, Eigen::MatrixXd& P) {
  auto a = as_array(obj, name);
  if (a.ndim() == 1) {
    P = to_vector(obj, name, 2).transpose();
    return true;
  }
  P = to_matrix(obj, name, -1, 2);
  return false;
}

// Segment obstacles: a (k, 4) array of rows (x0, y0, x1, y1), a list of
// ml.Segment objects, or None / [] for none.
inline Eigen::MatrixXd to_segments(py::handle obj, const char* name) {
  if (obj.is_none()) return Eigen::MatrixXd(0, 4);
  if (py::isinstance<py::sequence>(obj) && !py::isinstance<py::array>(obj) && py::len(obj) > 0 &&
      py::isinstance<motionlab::Segment>(py::reinterpret_borrow<py::sequence>(obj)[0])) {
    auto seq = py::reinterpret_borrow<py::sequence>(obj);
    Eigen::MatrixXd m(static_cast<Eigen::Index>(py::len(seq)), 4);
    for (size_t i = 0; i < py::len(seq); ++i) {
      if (!py::isinstance<motionlab::Segment>(seq[i]))
        throw py::value_error(std::string(name) + ": mixes Segment objects with other items");
      const auto s = seq[i].cast<motionlab::Segment>();
      m.row(static_cast<Eigen::Index>(i)) << s.a.x(), s.a.y(), s.b.x(), s.b.y();
    }
    motionlab::require_finite(m, name);
    return m;
  }
  auto a = as_array(obj, name);
  if (a.size() == 0) return Eigen::MatrixXd(0, 4);
  return to_matrix(obj, name, -1, 4);
}

inline double to_scalar(py::handle obj, const char* name, bool finite = true) {
  double v;
  try {
    v = obj.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": expected a number");
  }
  if (finite) motionlab::require_finite(v, name);
  return v;
}

// A message as valid UTF-8: bytes that do not form UTF-8 (e.g. quoted from a
// binary file) become \xNN, so Python gets the ValueError, not a
// UnicodeDecodeError while building it.
inline std::string utf8_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  const auto cont = [&s](size_t i) { return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80; };
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >= 0xC2 && c <= 0xDF) ? 2 : (c >= 0xE0 && c <= 0xEF) ? 3 : (c >= 0xF0 && c <= 0xF4) ? 4 : 0;
    for (size_t k = 1; k < n; ++k)
      if (!cont(i + k)) n = 0;
    if (n == 0) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

// Eigen matrix -> numpy array (copy, row-major), shape (rows, cols).
inline py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  Eigen::Map<RowMat>(out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

inline py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

}  // namespace motionlab_py

namespace pybind11 {
namespace detail {
template <>
struct type_caster<motionlab_py::Seed> {
  PYBIND11_TYPE_CASTER(motionlab_py::Seed, const_name("int | numpy.random.Generator | numpy.random.SeedSequence"));
  bool load(handle src, bool) {
    value.value = motionlab_py::to_seed(src, "seed");
    return true;
  }
  static handle cast(const motionlab_py::Seed& s, return_value_policy, handle) {
    return PyLong_FromUnsignedLongLong(s.value);
  }
};
}  // namespace detail
}  // namespace pybind11
