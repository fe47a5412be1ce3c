// Conversions of motionlab objects to and from Octave structs that more than
// one MEX module needs; each is defined once, in the module that owns the type.
#pragma once

#include <mex.h>

#include <memory>
#include <utility>
#include <vector>

#include "handles.hpp"
#include "motionlab/contact.hpp"
#include "motionlab/cuckoo.hpp"
#include "motionlab/evolution.hpp"
#include "motionlab/field.hpp"
#include "motionlab/fuzzy.hpp"
#include "motionlab/grid.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/line_field.hpp"
#include "motionlab/spline.hpp"

namespace motionlab_mex {
struct Options;

// An argument that is either a plain struct (rebuilt and validated for this
// call, as the ml_* functions always did) or a handle object of class B
// (the live object, with whatever it has cached): `arg->value` is the core
// object either way, `arg.live()` tells which.
template <class B>
class ObjectArg {
 public:
  template <class FromStruct>
  ObjectArg(const mxArray* a, const char* name, FromStruct from_struct) {
    if (is_handle_object(a)) {
      p_ = &get<B>(a, name);
    } else {
      own_ = std::make_unique<B>(from_struct(a, name));
      p_ = own_.get();
    }
  }
  B* operator->() const { return p_; }
  B& operator*() const { return *p_; }
  bool live() const { return !own_; }

 private:
  std::unique_ptr<B> own_;
  B* p_ = nullptr;
};

using FieldObject = Boxed<motionlab::PotentialField, ObjectType::potential_field>;
using LineFieldObject = Boxed<motionlab::LineObstacleField, ObjectType::line_field>;
using FuzzyObject = Boxed<motionlab::FuzzySystem, ObjectType::fuzzy_system>;

// mod_grid.cpp: a map with what planning derives from it, computed once per
// object and reused by every later call (the clearance of the costmap A*,
// ml_map_clearance; the map inflated by a robot radius).
struct MapObject : Boxed<motionlab::GridMap, ObjectType::grid_map> {
  using Boxed::Boxed;
  const motionlab::MatX& clearance();
  const motionlab::GridMap& inflated(double radius, const char* name);
  bool has_clearance() const { return clearance_ != nullptr; }
  int clearance_computations = 0;  // distance transforms run for this object
  int inflations = 0;              // inflations run for this object
  size_t cached_inflations() const { return inflated_.size(); }

 private:
  std::unique_ptr<motionlab::MatX> clearance_;
  std::vector<std::pair<double, motionlab::GridMap>> inflated_;  // a few radii, newest last
};

// mod_kinematics.cpp: struct from ml_planar_arm -> PlanarArm (validated).
motionlab::PlanarArm arm_from_struct(const mxArray* a, const char* name);

// mod_field.cpp: struct from ml_potential_field -> PotentialField (validated).
motionlab::PotentialField field_from_struct(const mxArray* s, const char* name = "f");
// A field argument: struct or MlPotentialField.
ObjectArg<FieldObject> pfield_arg(const mxArray* a, const char* name);
mxArray* pfield_struct(const motionlab::PotentialField& f);
// mod_field.cpp: the planner's name/value options and its result struct.
motionlab::GradientOptions gradient_options(const Options& opts);
mxArray* gradient_path_struct(const motionlab::GradientPath& p);
// mod_field.cpp: the 'part' option ('total' | 'attractive' | 'repulsive') of
// the point and line-obstacle fields.
motionlab::FieldPart part_option(const Options& opts);

// mod_line_field.cpp: struct from ml_line_obstacle_field -> LineObstacleField.
motionlab::LineObstacleField lfield_from_struct(const mxArray* s, const char* name);
ObjectArg<LineFieldObject> lfield_arg(const mxArray* a, const char* name);
mxArray* lfield_struct(const motionlab::LineObstacleField& f);

// mod_grid.cpp: struct from ml_grid_map / ml_grid_map_load <-> GridMap.
motionlab::GridMap map_from_struct(const mxArray* s, const char* name);
mxArray* map_struct(const motionlab::GridMap& m);
// A map argument: struct or MlGridMap.
ObjectArg<MapObject> map_arg(const mxArray* a, const char* name);

// mod_fuzzy.cpp: struct from ml_fuzzy_system -> FuzzySystem, and back.
motionlab::FuzzySystem fuzzy_from_struct(const mxArray* s, const char* name);
mxArray* fuzzy_struct(const motionlab::FuzzySystem& f);

// mod_cuckoo.cpp: the optimisers' name/value options (every option but the
// cost and bounds), the cost argument (function handle or test-function
// name) and the result structs, shared by ml_coa/... and the MlCOA/...
// classes (mod_objects.cpp).
motionlab::CuckooOptions cuckoo_options_from(const Options& opts, motionlab::CuckooVariant variant);
motionlab::GAOptions ga_options_from(const Options& opts);
std::unique_ptr<motionlab::Objective> cost_arg(const mxArray* a, Eigen::Index dim);
mxArray* cuckoo_result_struct(const motionlab::CuckooResult& r);
mxArray* ga_result_struct(const motionlab::GAResult& r);

// mod_timestep.cpp: struct from ml_point_robot / ml_two_link_dynamics -> Robot.
std::unique_ptr<motionlab::Robot> robot_from_struct(const mxArray* s, const char* name);

// mod_spline.cpp: CubicSpline -> pp-form struct (mkpp layout, plus maxima).
mxArray* spline_struct(const motionlab::CubicSpline& s);
}  // namespace motionlab_mex
