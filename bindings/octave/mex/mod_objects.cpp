// MEX commands that make the live objects behind the Octave handle classes
// (inst/Ml*.m) and the commands only objects have. Each class's constructor
// first makes the plain struct with its ml_* function (so bad arguments get
// that function's messages), then turns it into a live object here; the
// ml_* functions take the object wherever they take the struct.
//   h = map_object(m)                     m: struct of ml_grid_map / ml_grid_map_load
//   h = field_object(f)                   f: struct of ml_potential_field
//   h = lfield_object(f)                  f: struct of ml_line_obstacle_field
//   h = fuzzy_object(fs)                  fs: struct of ml_fuzzy_system, or FLL text
//   h = optimizer_object(kind, lower, upper, options...)   kind: coa | mcoa | emcoa | ga
//   r = optimizer_run(opt, cost [, seed]) the result struct of ml_coa/... or ml_ga
//   s = object_struct(obj)                the plain struct of a map, field or fuzzy system
//   s = map_object_info(m)                what a map object has cached
#include <memory>
#include <string>

#include "handles.hpp"
#include "mex_args.hpp"
#include "mex_types.hpp"
#include "mexutil.hpp"

using namespace motionlab;
using namespace motionlab_mex;

namespace {

// One optimiser with its bounds and options, run many times.
struct OptimizerObject : Object {
  static constexpr ObjectType tag = ObjectType::optimizer;
  ObjectType type() const override { return tag; }
  Eigen::Index dim = 0;
  std::unique_ptr<CuckooOptimizer> cuckoo;  // coa, mcoa, emcoa
  std::unique_ptr<GeneticAlgorithm> ga;     // ga
};

void cmd_map_object(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "map_object");
  plhs[0] = new_handle(std::make_unique<MapObject>(map_from_struct(prhs[0], "m")));
}

void cmd_field_object(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "field_object");
  plhs[0] = new_handle(std::make_unique<FieldObject>(field_from_struct(prhs[0], "f")));
}

void cmd_lfield_object(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "lfield_object");
  plhs[0] = new_handle(std::make_unique<LineFieldObject>(lfield_from_struct(prhs[0], "f")));
}

void cmd_fuzzy_object(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "fuzzy_object");
  if (prhs[0] != nullptr && mxIsChar(prhs[0]))
    plhs[0] = new_handle(std::make_unique<FuzzyObject>(FuzzySystem::from_fll(arg_string(prhs[0], "fll"))));
  else
    plhs[0] = new_handle(std::make_unique<FuzzyObject>(fuzzy_from_struct(prhs[0], "fs")));
}

void cmd_optimizer_object(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  if (nrhs < 3) need_args(nrhs, 3, 3, "optimizer_object");
  const std::string kind = arg_string(prhs[0], "kind");
  const VecX lower = arg_vector(prhs[1], "lower");
  const VecX upper = arg_vector(prhs[2], "upper");
  const Options opts(nrhs, prhs, 3);
  auto o = std::make_unique<OptimizerObject>();
  o->dim = lower.size();
  if (kind == "ga") {
    o->ga = std::make_unique<GeneticAlgorithm>(GeneticAlgorithm::real(lower, upper, ga_options_from(opts)));
  } else {
    CuckooVariant v;
    if (kind == "coa") v = CuckooVariant::coa;
    else if (kind == "mcoa") v = CuckooVariant::mcoa;
    else if (kind == "emcoa") v = CuckooVariant::emcoa;
    else invalid("kind", "expected 'coa', 'mcoa', 'emcoa' or 'ga', got '" + kind + "'");
    o->cuckoo = std::make_unique<CuckooOptimizer>(lower, upper, v, cuckoo_options_from(opts, v));
  }
  plhs[0] = new_handle(std::move(o));
}

// r = optimizer_run(opt, cost [, seed]): without a seed, the one of the options.
void cmd_optimizer_run(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 2, 3, "optimizer_run");
  // Pinned: the cost handle may delete the optimiser object while it runs.
  const std::shared_ptr<Object> pin = get_shared(prhs[0], ObjectType::optimizer, "opt");
  OptimizerObject& o = static_cast<OptimizerObject&>(*pin);
  std::unique_ptr<Objective> cost = cost_arg(prhs[1], o.dim);
  const bool seeded = nrhs > 2;
  const std::uint64_t seed = seeded ? seed_value(prhs[2], "seed") : 0;
  if (o.ga)
    plhs[0] = ga_result_struct(seeded ? o.ga->run(*cost, seed) : o.ga->run(*cost));
  else
    plhs[0] = cuckoo_result_struct(seeded ? o.cuckoo->run(*cost, seed) : o.cuckoo->run(*cost));
}

void cmd_object_struct(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "object_struct");
  const mxArray* a = prhs[0];
  if (mxIsClass(a, "MlGridMap")) plhs[0] = map_struct(get<MapObject>(a, "obj").value);
  else if (mxIsClass(a, "MlPotentialField")) plhs[0] = pfield_struct(get<FieldObject>(a, "obj").value);
  else if (mxIsClass(a, "MlLineObstacleField")) plhs[0] = lfield_struct(get<LineFieldObject>(a, "obj").value);
  else if (mxIsClass(a, "MlFuzzySystem")) plhs[0] = fuzzy_struct(get<FuzzyObject>(a, "obj").value);
  else invalid("obj", "must be an MlGridMap, MlPotentialField, MlLineObstacleField or MlFuzzySystem");
}

void cmd_map_object_info(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "map_object_info");
  const MapObject& m = get<MapObject>(prhs[0], "m");
  plhs[0] = make_struct({{"has_clearance_cache", mxCreateLogicalScalar(m.has_clearance())},
                         {"clearance_computations", to_mx(static_cast<double>(m.clearance_computations))},
                         {"inflations", to_mx(static_cast<double>(m.inflations))},
                         {"cached_inflations", to_mx(static_cast<double>(m.cached_inflations()))}});
}

}  // namespace

MOTIONLAB_MEX_COMMAND("map_object", cmd_map_object)
MOTIONLAB_MEX_COMMAND("field_object", cmd_field_object)
MOTIONLAB_MEX_COMMAND("lfield_object", cmd_lfield_object)
MOTIONLAB_MEX_COMMAND("fuzzy_object", cmd_fuzzy_object)
MOTIONLAB_MEX_COMMAND("optimizer_object", cmd_optimizer_object)
MOTIONLAB_MEX_COMMAND("optimizer_run", cmd_optimizer_run)
MOTIONLAB_MEX_COMMAND("object_struct", cmd_object_struct)
MOTIONLAB_MEX_COMMAND("map_object_info", cmd_map_object_info)
