// MEX commands of the evolutionary optimisers: the cuckoo variants (coa,
// mcoa, emcoa) and the real-coded GA (ga). The cost is a function handle
// called with a dim x m matrix (one candidate per COLUMN, as in the core)
// that returns m costs, or the name of a built-in test function.
#include <cmath>
#include <memory>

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

std::uint64_t seed_option(const Options& opts, std::uint64_t dflt) {
  const mxArray* a = opts.get("seed");
  if (a == nullptr) return dflt;
  const double s = arg_scalar(a, "seed");
  if (s < 0 || s != std::floor(s) || s > 9007199254740992.0)
    invalid("seed", "must be a non-negative integer");
  return static_cast<std::uint64_t>(s);
}

mxArray* vec_mx(const std::vector<double>& v) {
  return to_mx(MatX(Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()))));
}


void run_cuckoo(CuckooVariant variant, const char* cmd, int nlhs, mxArray* plhs[], int nrhs,
                const mxArray* prhs[]) {
  (void)nlhs;
  if (nrhs < 3) need_args(nrhs, 3, 3, cmd);
  const VecX lower = arg_vector(prhs[1], "lower");
  const VecX upper = arg_vector(prhs[2], "upper");
  const CuckooOptions o = options_from_pairs(cuckoo_option_table(variant), Options(nrhs, prhs, 3));
  CuckooOptimizer opt(lower, upper, variant, o);
  std::unique_ptr<Objective> cost = cost_arg(prhs[0], lower.size());
  const CuckooResult r = opt.run(*cost);
  plhs[0] = make_struct({{"best", to_mx(MatX(r.best))},
                         {"best_cost", to_mx(r.best_cost)},
                         {"evaluations", to_mx(static_cast<double>(r.evaluations))},
                         {"iterations", to_mx(static_cast<double>(r.iterations))},
                         {"history", vec_mx(r.history)},
                         {"mc_history", vec_mx(r.mc_history)},
                         {"status", to_mx(std::string(to_string(r.status)))}});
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

// ml_ga(cost, lower, upper, ...): real-coded GA inside the box.
void cmd_ga(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "ga");
  const VecX lower = arg_vector(prhs[1], "lower");
  const VecX upper = arg_vector(prhs[2], "upper");
  const GAOptions o = options_from_pairs(ga_option_table(Coding::real), Options(nrhs, prhs, 3));
  GeneticAlgorithm ga = GeneticAlgorithm::real(lower, upper, o);
  std::unique_ptr<Objective> cost = cost_arg(prhs[0], lower.size());
  const GAResult r = ga.run(*cost);
  plhs[0] = make_struct(
      {{"best", to_mx(MatX(r.best))},
       {"best_cost", to_mx(r.best_cost)},
       {"history", vec_mx(r.history)},
       {"evaluations", to_mx(static_cast<double>(r.evaluations))},
       {"generations", to_mx(static_cast<double>(r.generations))},
       {"status", to_mx(std::string(to_string(r.status)))}});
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
