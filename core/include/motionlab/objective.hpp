// The optimisers' shared vocabulary: a cost to minimise, evaluated in
// batches (one candidate per column). The GA, the cuckoo optimisers and the
// test functions of objectives.hpp all speak it.
#pragma once

#include <functional>

#include "motionlab/common.hpp"

namespace motionlab {

// A cost to MINIMISE over real vectors, evaluated in batches.
class Objective {
 public:
  virtual ~Objective() = default;
  virtual Eigen::Index dim() const = 0;
  // X is dim x m (one candidate per COLUMN); write m costs into cost. Must
  // not allocate (it is called inside the optimisers' generation loops).
  virtual void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const = 0;
};

// Wraps any callable void(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost).
class FunctionObjective : public Objective {
 public:
  using Function = std::function<void(const Eigen::Ref<const MatX>&, Eigen::Ref<VecX>)>;
  FunctionObjective(Eigen::Index dim, Function f);
  Eigen::Index dim() const override { return dim_; }
  void evaluate(const Eigen::Ref<const MatX>& X, Eigen::Ref<VecX> cost) const override {
    f_(X, cost);
  }

 private:
  Eigen::Index dim_;
  Function f_;
};

}  // namespace motionlab
