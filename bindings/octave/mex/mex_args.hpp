// Argument readers that several MEX modules share, defined once here: seeds,
// integer options and the fields of the structs the ml_* constructors make.
// Their messages are the ones the modules wrote before (tests and the
// Python-equality check compare them).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "mexutil.hpp"

namespace motionlab_mex {

// A seed: a whole number in 0..2^53 (every such double is exact).
inline std::uint64_t seed_value(const mxArray* a, const char* name) {
  const double v = arg_scalar(a, name);
  if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) motionlab::invalid(name, "must be a non-negative integer");
  return static_cast<std::uint64_t>(v);
}

// The option 'seed' (or `name`), `dflt` when absent.
inline std::uint64_t seed_option(const Options& opts, std::uint64_t dflt, const char* name = "seed") {
  const mxArray* a = opts.get(name);
  return a ? seed_value(a, name) : dflt;
}

// A whole number that fits an int.
inline int int_value(double v, const char* name) {
  if (v != std::floor(v) || std::abs(v) > 2147483647.0) motionlab::invalid(name, "must be an integer");
  return static_cast<int>(v);
}

inline int int_option(const Options& opts, const char* name, int dflt) {
  return int_value(opts.scalar(name, dflt), name);
}

// Field `field` of the 1x1 struct `s` the argument `name` holds; missing is
// an error naming the argument and, when given, the function that makes
// such a struct ("missing field 'goal' (make it with ml_potential_field)").
inline const mxArray* struct_field(const mxArray* s, const char* field, const std::string& name,
                                   const char* maker = nullptr, mwIndex k = 0) {
  const mxArray* v = mxGetField(s, k, field);
  if (v == nullptr)
    motionlab::invalid(name, std::string("missing field '") + field + "'" +
                                 (maker ? std::string(" (make it with ") + maker + ")" : std::string()));
  return v;
}

}  // namespace motionlab_mex
