// Helpers for the single MEX gateway: argument mapping onto Eigen without
// copying (Octave and Eigen are both column-major), result construction and
// a registry of command handlers filled in by each mod_<module>.cpp.
#pragma once

#include <mex.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "motionlab/common.hpp"

namespace motionlab_mex {

// Handlers receive the arguments after the command name.
using Handler = void (*)(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]);

inline std::map<std::string, Handler>& handlers() {
  static std::map<std::string, Handler> table;
  return table;
}

struct RegisterHandler {
  RegisterHandler(const char* name, Handler h) { handlers()[name] = h; }
};

#define MOTIONLAB_MEX_CAT2(a, b) a##b
#define MOTIONLAB_MEX_CAT(a, b) MOTIONLAB_MEX_CAT2(a, b)
// At file scope: MOTIONLAB_MEX_COMMAND("fk", cmd_fk)
#define MOTIONLAB_MEX_COMMAND(name, fn) \
  static ::motionlab_mex::RegisterHandler MOTIONLAB_MEX_CAT(motionlab_cmd_, __LINE__)(name, fn);

using ConstMap = Eigen::Map<const Eigen::MatrixXd>;

inline void need_args(int nrhs, int lo, int hi, const char* cmd) {
  if (nrhs < lo || nrhs > hi) {
    throw std::invalid_argument(std::string(cmd) + ": expected " + std::to_string(lo) +
                                (hi != lo ? " to " + std::to_string(hi) : std::string()) +
                                " arguments, got " + std::to_string(nrhs));
  }
}

inline void require_real_double(const mxArray* a, const char* name) {
  if (a == nullptr || !mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a))
    motionlab::invalid(name, "must be a real double array");
}

// Maps a real double matrix; rows/cols < 0 mean any.
inline ConstMap arg_matrix(const mxArray* a, const char* name, Eigen::Index rows = -1,
                           Eigen::Index cols = -1, bool finite = true) {
  require_real_double(a, name);
  if (mxGetNumberOfDimensions(a) > 2) motionlab::invalid(name, "must be a 2-D matrix");
  ConstMap m(mxGetPr(a), static_cast<Eigen::Index>(mxGetM(a)),
             static_cast<Eigen::Index>(mxGetN(a)));
  motionlab::require_shape(m, rows, cols, name);
  if (finite) motionlab::require_finite(m, name);
  return m;
}

// Maps a vector (row or column); n < 0 means any length.
inline Eigen::Map<const Eigen::VectorXd> arg_vector(const mxArray* a, const char* name,
                                                    Eigen::Index n = -1, bool finite = true) {
  require_real_double(a, name);
  if (mxGetNumberOfDimensions(a) > 2 || (mxGetM(a) > 1 && mxGetN(a) > 1))
    motionlab::invalid(name, "must be a vector");
  Eigen::Map<const Eigen::VectorXd> v(mxGetPr(a), static_cast<Eigen::Index>(mxGetNumberOfElements(a)));
  if (n >= 0) motionlab::require_size(v, n, name);
  if (finite) motionlab::require_finite(v, name);
  return v;
}

inline double arg_scalar(const mxArray* a, const char* name, bool finite = true) {
  require_real_double(a, name);
  if (mxGetNumberOfElements(a) != 1) motionlab::invalid(name, "must be a scalar");
  double v = mxGetScalar(a);
  if (finite) motionlab::require_finite(v, name);
  return v;
}

inline bool arg_bool(const mxArray* a, const char* name) {
  if (a == nullptr || mxGetNumberOfElements(a) != 1 || !(mxIsLogical(a) || mxIsDouble(a)) || mxIsComplex(a) ||
      (mxIsDouble(a) && std::isnan(mxGetScalar(a))))
    motionlab::invalid(name, "must be a logical scalar");
  return mxIsLogical(a) ? mxIsLogicalScalarTrue(a) : mxGetScalar(a) != 0.0;
}

inline std::string arg_string(const mxArray* a, const char* name) {
  // A char matrix would be read column by column into garbage: one row only.
  if (a == nullptr || !mxIsChar(a) || mxGetNumberOfDimensions(a) > 2 || (mxGetM(a) > 1))
    motionlab::invalid(name, "must be a string");
  char* s = mxArrayToString(a);
  std::string out(s ? s : "");
  mxFree(s);
  return out;
}

inline mxArray* to_mx(const Eigen::MatrixXd& m) {
  mxArray* a = mxCreateDoubleMatrix(static_cast<mwSize>(m.rows()), static_cast<mwSize>(m.cols()), mxREAL);
  Eigen::Map<Eigen::MatrixXd>(mxGetPr(a), m.rows(), m.cols()) = m;
  return a;
}

inline mxArray* to_mx(double v) { return mxCreateDoubleScalar(v); }
inline mxArray* to_mx(const std::string& s) { return mxCreateString(s.c_str()); }

// Builds a 1x1 struct from (field, value) pairs, e.g.
//   plhs[0] = make_struct({{"q", to_mx(q)}, {"status", to_mx("converged")}});
inline mxArray* make_struct(const std::vector<std::pair<const char*, mxArray*>>& fields) {
  std::vector<const char*> names;
  for (const auto& f : fields) names.push_back(f.first);
  mxArray* s = mxCreateStructMatrix(1, 1, static_cast<int>(names.size()), names.data());
  for (size_t i = 0; i < fields.size(); ++i) mxSetFieldByNumber(s, 0, static_cast<int>(i), fields[i].second);
  return s;
}

// Name/value options after the positional arguments: opts("tol", 1e-10).
struct Options {
  std::map<std::string, const mxArray*> values;
  Options(int nrhs, const mxArray* prhs[], int first) {
    if ((nrhs - first) % 2 != 0) motionlab::invalid("options", "expected name/value pairs");
    for (int i = first; i < nrhs; i += 2) values[arg_string(prhs[i], "option name")] = prhs[i + 1];
  }
  const mxArray* get(const char* name) const {
    auto it = values.find(name);
    return it == values.end() ? nullptr : it->second;
  }
  double scalar(const char* name, double dflt) const {
    auto a = get(name);
    return a ? arg_scalar(a, name) : dflt;
  }
  bool flag(const char* name, bool dflt) const {
    auto a = get(name);
    return a ? arg_bool(a, name) : dflt;
  }
  // The option's current spelling `name`, or its old spelling `old` when that
  // was given (accepted for one release, with a warning motionlab:deprecated;
  // e.g. 'max_iter' for 'max_iterations', the Python keyword). Both is an error.
  const char* spelled(const char* name, const char* old) const {
    if (!get(old)) return name;
    if (get(name)) motionlab::invalid(name, std::string("given twice (also as '") + old + "')");
    mexWarnMsgIdAndTxt("motionlab:deprecated", "'%s' is deprecated: use '%s'", old, name);
    return old;
  }
  // Options never looked up are an error: a typo must not be silently ignored.
  void check_known(const std::vector<std::string>& known) const {
    for (const auto& kv : values) {
      bool ok = false;
      for (const auto& k : known) ok = ok || k == kv.first;
      if (!ok) motionlab::invalid(kv.first, "unknown option");
    }
  }
};

}  // namespace motionlab_mex
