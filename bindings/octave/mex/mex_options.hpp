// Name/value pairs into an options struct through its core table
// (core/include/motionlab/option_table.hpp): the gateway converts Octave
// values to the core's OptionValue and the table does every check, so no
// option name, default or range is written here and Octave's errors are
// Python's.
#pragma once

#include <string>
#include <vector>

#include "mexutil.hpp"
#include "motionlab/option_table.hpp"

namespace motionlab_mex {

// A numeric or logical scalar, or a char row, as the table's input.
inline motionlab::OptionValue option_value(const motionlab::OptionSpec& spec, const mxArray* a) {
  const bool scalar = mxGetNumberOfElements(a) == 1 && !mxIsComplex(a);
  if (mxIsChar(a) && mxGetM(a) <= 1) return motionlab::OptionValue{arg_string(a, spec.name.c_str())};
  if (scalar && mxIsLogical(a)) return motionlab::OptionValue{mxIsLogicalScalarTrue(a)};
  if (scalar && mxIsNumeric(a)) return motionlab::OptionValue{mxGetScalar(a)};
  motionlab::option_type_error(spec, std::string("a ") + mxGetClassName(a) + " array of size " +
                                         std::to_string(mxGetM(a)) + "x" + std::to_string(mxGetN(a)));
}

// opts with the pair of an old spelling renamed to the current one
// (Options::spelled warns motionlab:deprecated; both spellings is an error).
inline Options respelled(Options opts, const char* name, const char* old) {
  if (std::string(opts.spelled(name, old)) == old) {
    opts.values[name] = opts.values[old];
    opts.values.erase(old);
  }
  return opts;
}

template <class O>
O options_from_pairs(const motionlab::OptionTable<O>& t, const Options& opts, O o = {}) {
  for (const auto& [name, value] : opts.values) t.set(o, name, option_value(t.spec(name), value));
  t.validate(o);
  return o;
}

// The same for a command that also takes pairs outside the table (arrays
// such as joint limits, read by the command itself): those names are skipped
// here, and an unknown name's message lists them with the table's.
template <class O>
O options_from_pairs(const motionlab::OptionTable<O>& t, const Options& opts,
                     const std::vector<std::string>& others, O o = {}) {
  Options rest = opts;
  for (const auto& name : others) rest.values.erase(name);
  for (const auto& kv : rest.values)
    if (t.find(kv.first) == nullptr) {
      std::vector<std::string> known = t.names();
      known.insert(known.end(), others.begin(), others.end());
      motionlab::option_unknown(t.owner(), kv.first, known);
    }
  return options_from_pairs(t, rest, std::move(o));
}

// The pairs of a command that are not fields of its options struct (vector
// bounds, gains, a function's own argument such as A*'s 'inflate'): moved
// out of `all`, so the rest goes to options_from_pairs and any unknown name
// is the table's error.
inline Options take_pairs(Options& all, const std::vector<std::string>& names) {
  Options own = all;
  own.values.clear();
  for (const std::string& n : names) {
    auto it = all.values.find(n);
    if (it == all.values.end()) continue;
    own.values.insert(*it);
    all.values.erase(it);
  }
  return own;
}

}  // namespace motionlab_mex
