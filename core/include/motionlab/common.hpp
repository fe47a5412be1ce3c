// Shared validation helpers and small types used by every core module.
// Invalid input is rejected before any work with std::invalid_argument whose
// message starts with the argument's name (docs/models/conventions.md, "Errors").
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>

namespace motionlab {

// Numbers in error messages: integers as they are, reals with 6 significant
// digits ("-1", "0.25", "1e+308") rather than std::to_string's "-1.000000".
template <class T>
std::string fmt(T v) {
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else {
    std::ostringstream s;
    s.precision(6);
    s << static_cast<double>(v);
    return s.str();
  }
}

// Shortest decimal text that reads back to exactly v (writers whose files
// must load back bit for bit: map YAML, FLL).
inline std::string number_text(double v) {
  char buf[40];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

using Vec2 = Eigen::Vector2d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

[[noreturn]] inline void invalid(const std::string& arg, const std::string& what) {
  throw std::invalid_argument(arg + ": " + what);
}

inline void require(bool ok, const std::string& arg, const std::string& what) {
  if (!ok) invalid(arg, what);
}

inline void require_finite(double v, const std::string& arg) {
  if (!std::isfinite(v)) invalid(arg, "must be finite (got " + fmt(v) + ")");
}

inline void require_positive(double v, const std::string& arg) {
  require_finite(v, arg);
  if (!(v > 0.0)) invalid(arg, "must be positive (got " + fmt(v) + ")");
}

inline void require_nonnegative(double v, const std::string& arg) {
  require_finite(v, arg);
  if (!(v >= 0.0)) invalid(arg, "must be non-negative (got " + fmt(v) + ")");
}

template <class Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const std::string& arg) {
  if (!m.derived().allFinite()) invalid(arg, "must contain only finite values (found NaN or inf)");
}

template <class Derived>
void require_shape(const Eigen::DenseBase<Derived>& m, Eigen::Index rows, Eigen::Index cols,
                   const std::string& arg) {
  // rows/cols < 0 mean "any".
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols)) {
    std::ostringstream s;
    s << "expected shape (" << (rows >= 0 ? fmt(rows) : std::string("m")) << ", "
      << (cols >= 0 ? fmt(cols) : std::string("n")) << "), got (" << m.rows() << ", "
      << m.cols() << ")";
    invalid(arg, s.str());
  }
}

template <class Derived>
void require_size(const Eigen::DenseBase<Derived>& v, Eigen::Index n, const std::string& arg) {
  if (v.size() != n) {
    invalid(arg, "expected " + fmt(n) + " values, got " + fmt(v.size()));
  }
}

template <class Derived>
void require_nonempty(const Eigen::DenseBase<Derived>& v, const std::string& arg) {
  if (v.size() == 0) invalid(arg, "must not be empty");
}

}  // namespace motionlab
