// MEX commands of the evolutionary optimisers: the cuckoo variants (coa,
// mcoa, emcoa) and the real-coded GA (ga). The cost is a function handle
// called with a dim x m matrix (one candidate per COLUMN, as in the core)
// that returns m costs, or the name of a built-in test function.
#include <cmath>
#include <memory>

#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mex_options.hpp"
#include "mexutil.hpp"
#include "motionlab/cuckoo.hpp"
#include "motionlab/evolution.hpp"
#include "motionlab/objectives.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

// A function handle seen as an Objective. An error raised inside the handle
// arrives as a C++ exception (Octave's execution_exception derives from
// std::runtime_error); it is re-raised by the gateway as
// motionlab:runtimeError carrying the handle's own message.
class HandleObjective : public Objective {
 public:
  HandleObjective(const mxArray* fh, Eigen::Index dim) : fh_(const_cast<mxArray*>(fh)), dim_(dim) {}
  Eigen::Index dim() const override { return dim_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override {
    const Eigen::Index m = X.cols();
    mxArray* in[2] = {fh_, mxCreateDoubleMatrix(static_cast<mwSize>(dim_), static_cast<mwSize>(m), mxREAL)};
    Eigen::Map<MatX>(mxGetPr(in[1]), dim_, m) = X;
    mxArray* out = nullptr;
    std::unique_ptr<mxArray, void (*)(mxArray*)> xin(in[1], mxDestroyArray);
    try {
      mexCallMATLAB(1, &out, 2, in, "feval");
    } catch (const std::exception& e) {
      // Octave's own error (an execution_exception, a std::runtime_error):
      // passed on with the handle's message; the gateway raises it.
      throw std::runtime_error(std::string("cost: ") + e.what());
    }
    std::unique_ptr<mxArray, void (*)(mxArray*)> hold(out, mxDestroyArray);
    if (out == nullptr || !mxIsDouble(out) || mxIsComplex(out) ||
        mxGetNumberOfElements(out) != static_cast<size_t>(m) ||
        (mxGetM(out) != 1 && mxGetN(out) != 1))
      invalid("cost", "the function handle must return " + fmt(m) +
                          " real costs (a vector) for a " + fmt(dim_) + "x" + fmt(m) + " matrix");
    const double* p = mxGetPr(out);
    for (Eigen::Index j = 0; j < m; ++j) {
      if (std::isnan(p[j])) invalid("cost", "the function handle returned NaN");
      cost[j] = p[j];
    }
  }

 private:
  mxArray* fh_;
  Eigen::Index dim_;
};

}  // namespace

namespace motionlab_mex {

std::unique_ptr<Objective> cost_arg(const mxArray* a, Eigen::Index dim) {
  if (a != nullptr && mxIsClass(a, "function_handle"))
    return std::make_unique<HandleObjective>(a, dim);
  if (a != nullptr && mxIsChar(a)) {
    const std::string name = arg_string(a, "cost");
    if (name == "sphere") return std::make_unique<Sphere>(dim);
    if (name == "rastrigin") return std::make_unique<Rastrigin>(dim);
    if (name == "rosenbrock") return std::make_unique<Rosenbrock>(dim);
    if (name == "ackley") return std::make_unique<Ackley>(dim);
    invalid("cost", "unknown test function '" + name +
                        "' (expected 'sphere', 'rastrigin', 'rosenbrock' or 'ackley')");
  }
  invalid("cost", "must be a function handle or the name of a test function");
}

static mxArray* vec_mx(const std::vector<double>& v) {
  return to_mx(MatX(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()))));
}


// Every option of ml_coa / ml_mcoa / ml_emcoa (and MlCOA/...), through the
// core's table: an unknown or refused one is an error naming it.
CuckooOptions cuckoo_options_from(const Options& opts, CuckooVariant variant) {
  return options_from_pairs(cuckoo_option_table(variant), opts);
}

mxArray* cuckoo_result_struct(const CuckooResult& r) {
  return make_struct({{"best", to_mx(MatX(r.best))},
                         {"best_cost", to_mx(r.best_cost)},
                         {"evaluations", to_mx(static_cast<double>(r.evaluations))},
                         {"iterations", to_mx(static_cast<double>(r.iterations))},
                         {"history", vec_mx(r.history)},
                         {"mc_history", vec_mx(r.mc_history)},
                         {"status", to_mx(std::string(to_string(r.status)))}});
}

}  // namespace motionlab_mex

namespace {

void run_cuckoo(CuckooVariant variant, const char* cmd, int nlhs, mxArray* plhs[], int nrhs,
                const mxArray* prhs[]) {
  (void)nlhs;
  if (nrhs < 3) need_args(nrhs, 3, 3, cmd);
  const VecX lower = arg_vector(prhs[1], "lower");
  const VecX upper = arg_vector(prhs[2], "upper");
  Options opts(nrhs, prhs, 3);
  CuckooOptimizer opt(lower, upper, variant, cuckoo_options_from(opts, variant));
  std::unique_ptr<Objective> cost = cost_arg(prhs[0], lower.size());
  plhs[0] = cuckoo_result_struct(opt.run(*cost));
}

void cmd_coa(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  run_cuckoo(CuckooVariant::coa, "coa", nlhs, plhs, nrhs, prhs);
}
void cmd_mcoa(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  run_cuckoo(CuckooVariant::mcoa, "mcoa", nlhs, plhs, nrhs, prhs);
}
void cmd_emcoa(int nlhs, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  run_cuckoo(CuckooVariant::emcoa, "emcoa", nlhs, plhs, nrhs, prhs);
}

}  // namespace

namespace motionlab_mex {

// Every option of ml_ga (and MlGA); an unknown one is an error.
GAOptions ga_options_from(const Options& opts) {
  return options_from_pairs(ga_option_table(Coding::real), opts);
}

mxArray* ga_result_struct(const GAResult& r) {
  return make_struct(
      {{"best", to_mx(MatX(r.best))},
       {"best_cost", to_mx(r.best_cost)},
       {"history", vec_mx(r.history)},
       {"evaluations", to_mx(static_cast<double>(r.evaluations))},
       {"generations", to_mx(static_cast<double>(r.generations))},
       {"status", to_mx(std::string(to_string(r.status)))}});
}

}  // namespace motionlab_mex

namespace {

// ml_ga(cost, lower, upper, ...): real-coded GA inside the box.
void cmd_ga(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "ga");
  const VecX lower = arg_vector(prhs[1], "lower");
  const VecX upper = arg_vector(prhs[2], "upper");
  Options opts(nrhs, prhs, 3);
  GeneticAlgorithm ga = GeneticAlgorithm::real(lower, upper, ga_options_from(opts));
  std::unique_ptr<Objective> cost = cost_arg(prhs[0], lower.size());
  plhs[0] = ga_result_struct(ga.run(*cost));
}

void cmd_emcoa_mc(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 3, 4, "emcoa_motion_coefficient");
  const double U = arg_scalar(prhs[0], "U", false);
  const double b = arg_scalar(prhs[1], "b", false);
  const bool inside = arg_bool(prhs[2], "inside");
  const double cap = nrhs > 3 ? arg_scalar(prhs[3], "cap", false) : 10.0;
  plhs[0] = to_mx(emcoa_motion_coefficient(U, b, inside, cap));
}

}  // namespace

MOTIONLAB_MEX_COMMAND("coa", cmd_coa)
MOTIONLAB_MEX_COMMAND("mcoa", cmd_mcoa)
MOTIONLAB_MEX_COMMAND("emcoa", cmd_emcoa)
MOTIONLAB_MEX_COMMAND("ga", cmd_ga)
MOTIONLAB_MEX_COMMAND("emcoa_motion_coefficient", cmd_emcoa_mc)
