// MEX commands of the fuzzy engine. A fuzzy system travels through Octave as
// a plain struct whose field `fll` holds its FLL text (the other fields,
// name/inputs/outputs/rules/defuzzifier, are for reading); every command
// rebuilds the system from that text, which is exact (FLL round trip). An
// MlFuzzySystem object holds the system itself and parses it once.
#include <memory>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"
#include "motionlab/fuzzy.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

mxArray* cellstr(const std::vector<std::string>& v) {
  mxArray* c = mxCreateCellMatrix(1, v.size());
  for (size_t i = 0; i < v.size(); ++i) mxSetCell(c, i, mxCreateString(v[i].c_str()));
  return c;
}

}  // namespace

namespace motionlab_mex {

mxArray* fuzzy_struct(const FuzzySystem& f) {
  std::vector<std::string> in, out, rules;
  for (const auto& v : f.inputs()) in.push_back(v.name);
  for (const auto& v : f.outputs()) out.push_back(v.name);
  for (const auto& r : f.rules()) rules.push_back(r.text);
  return make_struct({{"fll", to_mx(f.to_fll())},
                      {"name", to_mx(f.name())},
                      {"inputs", cellstr(in)},
                      {"outputs", cellstr(out)},
                      {"rules", cellstr(rules)},
                      {"defuzzifier", to_mx(std::string(to_string(f.defuzzifier())))}});
}

// The system of a struct from ml_fuzzy_system, parsed from its FLL text.
FuzzySystem fuzzy_from_struct(const mxArray* s, const char* name) {
  if (s == nullptr || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
    invalid(name, "must be a fuzzy-system struct (from ml_fuzzy_system) or an MlFuzzySystem");
  return FuzzySystem::from_fll(
      arg_string(struct_field(s, "fll", name, "ml_fuzzy_system"), (std::string(name) + ".fll").c_str()));
}

}  // namespace motionlab_mex

namespace {

// A system argument: a struct (parsed for this call) or an MlFuzzySystem.
ObjectArg<FuzzyObject> fuzzy_arg(const mxArray* a) {
  return ObjectArg<FuzzyObject>(a, "fs", [](const mxArray* s, const char* n) { return fuzzy_from_struct(s, n); });
}

const mxArray* field_of(const mxArray* s, mwIndex k, const char* field, const std::string& where) {
  return struct_field(s, field, where, nullptr, k);
}

// inputs / outputs: struct arrays with fields name, range [lo hi], terms
// (k x 3 cell {name, kind, params}); outputs may carry `default`.
void add_variables(FuzzySystem& f, const mxArray* s, bool output, const char* arg) {
  if (mxIsEmpty(s)) return;
  if (!mxIsStruct(s)) invalid(arg, "must be a struct array with fields name, range, terms");
  for (mwIndex k = 0; k < mxGetNumberOfElements(s); ++k) {
    const std::string where = std::string(arg) + "(" + std::to_string(k + 1) + ")";
    const std::string name = arg_string(field_of(s, k, "name", where), (where + ".name").c_str());
    const auto range = arg_vector(field_of(s, k, "range", where), (where + ".range").c_str(), 2);
    // The core names its own parameters (name, lo, hi); prefixed with the
    // struct element so the message points at inputs(k) / outputs(k).
    try {
      if (output) {
        const mxArray* d = mxGetField(s, k, "default");
        const double dflt = (d == nullptr || mxIsEmpty(d)) ? 0.0 : arg_scalar(d, (where + ".default").c_str());
        f.add_output(name, range[0], range[1], dflt);
      } else {
        f.add_input(name, range[0], range[1]);
      }
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.compare(0, where.size(), where) == 0) throw;
      invalid(where, what);
    }
    const mxArray* terms = field_of(s, k, "terms", where);
    if (mxIsEmpty(terms)) continue;
    if (!mxIsCell(terms) || mxGetN(terms) != 3)
      invalid(where + ".terms", "must be a k x 3 cell {name, kind, params; ...}");
    const mwSize nt = mxGetM(terms);
    for (mwIndex i = 0; i < nt; ++i) {
      const std::string tn = arg_string(mxGetCell(terms, i), (where + ".terms name").c_str());
      const std::string kind = arg_string(mxGetCell(terms, i + nt), "kind");
      const auto p = arg_vector(mxGetCell(terms, i + 2 * nt), "params", -1, false);
      f.add_term(name, tn, term_kind_from_string(kind), std::vector<double>(p.data(), p.data() + p.size()));
    }
  }
}

void cmd_fuzzy_system(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs == 1) {
    plhs[0] = fuzzy_struct(FuzzySystem::from_fll(arg_string(prhs[0], "fll")));
    return;
  }
  need_args(nrhs, 3, 5, "fuzzy_system");
  FuzzySystem f;
  add_variables(f, prhs[0], false, "inputs");
  add_variables(f, prhs[1], true, "outputs");
  f.add_rules(arg_string(prhs[2], "rules"));
  Options opts(nrhs, prhs, 3);
  opts.check_known({"name"});
  if (const mxArray* n = opts.get("name")) f.set_name(arg_string(n, "name"));
  plhs[0] = fuzzy_struct(f);
}

void cmd_fuzzy_correction_unit(int, mxArray* plhs[], int nrhs, const mxArray*[]) {
  need_args(nrhs, 0, 0, "fuzzy_correction_unit");
  plhs[0] = fuzzy_struct(correction_unit());
}

void cmd_fuzzy_to_fll(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "fuzzy_to_fll");
  plhs[0] = to_mx(fuzzy_arg(prhs[0])->value.to_fll());
}

// [Y, fired, activations] = fuzzy_evaluate(fs, X, 'defuzzifier', d)
void cmd_fuzzy_evaluate(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 2) need_args(nrhs, 2, 2, "fuzzy_evaluate");
  const auto fa = fuzzy_arg(prhs[0]);
  FuzzySystem& f = fa->value;
  const int ni = f.num_inputs(), no = f.num_outputs(), nr = f.num_rules();
  // NaN is left to the core, whose message names the input variable.
  const ConstMap X = arg_matrix(prhs[1], "X", -1, ni, false);
  Options opts(nrhs, prhs, 2);
  opts.check_known({"defuzzifier"});
  Defuzzifier d = f.defuzzifier();
  if (const mxArray* a = opts.get("defuzzifier")) d = defuzzifier_from_string(arg_string(a, "defuzzifier"));
  const Eigen::Index m = X.rows();
  for (Eigen::Index i = 0; i < m; ++i)
    for (int j = 0; j < ni; ++j)
      // Word for word the core's batch message (0-based row), as Python reports it.
      if (!std::isfinite(X(i, j)))
        invalid(f.inputs()[j].name, "must be finite (row " + fmt(i) + " is " + fmt(X(i, j)) + ")");
  mxArray* Y = mxCreateDoubleMatrix(m, no, mxREAL);
  mxArray* F = mxCreateLogicalMatrix(m, no);
  mxArray* A = mxCreateDoubleMatrix(m, nr, mxREAL);
  double* y = mxGetPr(Y);
  mxLogical* fired = mxGetLogicals(F);
  double* act = mxGetPr(A);
  std::vector<double> in(ni), out(no);
  for (Eigen::Index i = 0; i < m; ++i) {
    for (int j = 0; j < ni; ++j) in[j] = X(i, j);
    f.evaluate(in.data(), out.data(), d);
    for (int j = 0; j < no; ++j) {
      y[i + j * m] = out[j];
      fired[i + j * m] = f.fired(j);
    }
    for (int r = 0; r < nr; ++r) act[i + r * m] = f.activations()[r];
  }
  plhs[0] = Y;
  if (nlhs > 1) plhs[1] = F; else mxDestroyArray(F);
  if (nlhs > 2) plhs[2] = A; else mxDestroyArray(A);
}

void cmd_fuzzy_membership(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 4, 4, "fuzzy_membership");
  const auto fa = fuzzy_arg(prhs[0]);
  const FuzzySystem& f = fa->value;
  const std::string var = arg_string(prhs[1], "variable"), term = arg_string(prhs[2], "term");
  const ConstMap x = arg_matrix(prhs[3], "x");
  f.membership(var, term, 0.0);  // names are checked even for an empty x
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (Eigen::Index i = 0; i < x.size(); ++i) out.data()[i] = f.membership(var, term, x.data()[i]);
  plhs[0] = to_mx(out);
}

}  // namespace

MOTIONLAB_MEX_COMMAND("fuzzy_system", cmd_fuzzy_system)
MOTIONLAB_MEX_COMMAND("fuzzy_correction_unit", cmd_fuzzy_correction_unit)
MOTIONLAB_MEX_COMMAND("fuzzy_to_fll", cmd_fuzzy_to_fll)
MOTIONLAB_MEX_COMMAND("fuzzy_evaluate", cmd_fuzzy_evaluate)
MOTIONLAB_MEX_COMMAND("fuzzy_membership", cmd_fuzzy_membership)
