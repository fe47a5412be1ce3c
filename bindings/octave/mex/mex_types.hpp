// Conversions of motionlab objects to and from Octave structs that more than
// one MEX module needs; each is defined once, in the module that owns the type.
#pragma once

#include <mex.h>

#include "motionlab/field.hpp"
#include "motionlab/kinematics.hpp"
#include "motionlab/spline.hpp"

namespace motionlab_mex {
struct Options;

// mod_kinematics.cpp: struct from ml_planar_arm -> PlanarArm (validated).
motionlab::PlanarArm arm_from_struct(const mxArray* a, const char* name);

// mod_field.cpp: struct from ml_potential_field -> PotentialField (validated).
motionlab::PotentialField field_from_struct(const mxArray* s);
// mod_field.cpp: the planner's name/value options and its result struct.
motionlab::GradientOptions gradient_options(const Options& opts);
mxArray* gradient_path_struct(const motionlab::GradientPath& p);
int int_option(const Options& opts, const char* name, int dflt);

// mod_spline.cpp: CubicSpline -> pp-form struct (mkpp layout, plus maxima).
mxArray* spline_struct(const motionlab::CubicSpline& s);
}  // namespace motionlab_mex
