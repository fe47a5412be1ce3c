// The registry of live core objects (handles.hpp) and its commands:
//   motionlab_mex('object_delete', h)   frees h; a freed or stale h is an error
//   motionlab_mex('object_release', h)  frees h if live; returns whether it was
//   motionlab_mex('object_info', h)     struct: class, id, live
//   motionlab_mex('objects')            number of live objects
// h is a handle object or its raw handle [session id].
#include "handles.hpp"

#include <cmath>
#include <map>
#include <random>

#include "mexutil.hpp"

using motionlab::invalid;

namespace motionlab_mex {

const char* class_name(ObjectType t) {
  switch (t) {
    case ObjectType::grid_map: return "MlGridMap";
    case ObjectType::fuzzy_system: return "MlFuzzySystem";
    case ObjectType::potential_field: return "MlPotentialField";
    case ObjectType::line_field: return "MlLineObstacleField";
    case ObjectType::optimizer: return "MlOptimizer";
  }
  return "object";
}

namespace {

struct Registry {
  double session;
  double next_id = 1;
  std::map<double, std::shared_ptr<Object>> objects;
  Registry() {
    // A fresh number per load of the MEX (see handles.hpp); 2^31 values
    // make a collision with the session of an old handle unlikely.
    std::random_device rd;
    session = 1.0 + static_cast<double>(rd() % 2147483647u);
  }
};

std::unique_ptr<Registry>& registry_slot() {
  static std::unique_ptr<Registry> r;
  return r;
}

// Freed before the MEX is unloaded (clear all, clear functions, exit).
void free_registry() { registry_slot().reset(); }

Registry& registry() {
  auto& r = registry_slot();
  if (!r) {
    r = std::make_unique<Registry>();
    mexAtExit(free_registry);
  }
  return *r;
}

struct Raw {
  double session, id;
  bool empty;  // a bare MlObject(), which holds no native object
};

bool is_raw(const mxArray* a) {
  return a != nullptr && mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a) && mxGetNumberOfElements(a) == 2;
}

std::string describe(const mxArray* a) {
  return a == nullptr ? std::string("nothing") : std::string("a ") + mxGetClassName(a);
}

Raw raw_of(const mxArray* a, const char* name, const char* expected) {
  const mxArray* h = a;
  std::unique_ptr<mxArray, void (*)(mxArray*)> prop(nullptr, mxDestroyArray);
  if (is_handle_object(a)) {
    prop.reset(mxGetProperty(a, 0, "handle_"));
    h = prop.get();
    if (h != nullptr && mxIsDouble(h) && mxGetNumberOfElements(h) == 0) return {0, 0, true};
  }
  if (!is_raw(h))
    invalid(name, std::string("must be an ") + expected + " (a motionlab handle object), got " + describe(a));
  const double* p = mxGetPr(h);
  for (int i = 0; i < 2; ++i)
    if (!(p[i] >= 1 && p[i] == std::floor(p[i]) && p[i] < 9007199254740992.0))
      invalid(name, "is not a motionlab handle [session id]");
  return {p[0], p[1], false};
}

std::string id_text(double id) { return std::to_string(static_cast<long long>(id)); }

// The registry's entry of `a`, or end() for a freed handle of this session;
// a stale (earlier-session) or deleted object is an error when `strict`.
std::map<double, std::shared_ptr<Object>>::iterator find(const mxArray* a, const char* name, const char* expected,
                                                         bool strict, bool& found) {
  Registry& reg = registry();
  found = false;
  const Raw r = raw_of(a, name, expected);
  if (r.empty) {
    if (strict) invalid(name, std::string("the ") + mxGetClassName(a) + " holds no native object");
    return reg.objects.end();
  }
  if (r.session != reg.session) {
    if (strict)
      invalid(name, "stale handle " + id_text(r.id) +
                        ": it belongs to an earlier load of the MEX, whose objects were freed when it was cleared"
                        " (clear all, clear functions); make the object again");
    return reg.objects.end();
  }
  auto it = reg.objects.find(r.id);
  if (it == reg.objects.end()) {
    if (strict) invalid(name, "the object was deleted (handle " + id_text(r.id) + " is freed)");
    return it;
  }
  found = true;
  return it;
}

}  // namespace

bool is_handle_object(const mxArray* a) {
  if (a == nullptr || mxIsStruct(a) || mxIsNumeric(a) || mxIsChar(a) || mxIsCell(a) || mxIsLogical(a) ||
      mxIsClass(a, "function_handle"))
    return false;
  mxArray* p = mxGetProperty(a, 0, "handle_");
  if (p == nullptr) return false;
  mxDestroyArray(p);
  return true;
}

mxArray* new_handle(std::unique_ptr<Object> o) {
  Registry& reg = registry();
  const double id = reg.next_id++;
  reg.objects.emplace(id, std::move(o));
  mxArray* h = mxCreateDoubleMatrix(1, 2, mxREAL);
  mxGetPr(h)[0] = reg.session;
  mxGetPr(h)[1] = id;
  return h;
}

std::shared_ptr<Object> get_shared(const mxArray* a, ObjectType tag, const char* name) {
  bool found;
  auto it = find(a, name, class_name(tag), true, found);
  const std::shared_ptr<Object>& o = it->second;
  if (o->type() != tag)
    invalid(name, std::string("is an ") + class_name(o->type()) + ", expected an " + class_name(tag));
  return o;
}

Object& get_object(const mxArray* a, ObjectType tag, const char* name) { return *get_shared(a, tag, name); }

bool free_handle(const mxArray* a, const char* name, bool strict) {
  bool found;
  auto it = find(a, name, "object", strict, found);
  if (!found) return false;
  registry().objects.erase(it);
  return true;
}

size_t live_objects() {
  auto& r = registry_slot();
  return r ? r->objects.size() : 0;
}

namespace {

void cmd_object_delete(int, mxArray*[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "object_delete");
  free_handle(prhs[0], "h", true);
}

void cmd_object_release(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "object_release");
  plhs[0] = mxCreateLogicalScalar(free_handle(prhs[0], "h", false));
}

void cmd_object_info(int, mxArray* plhs[], int nrhs, const mxArray* prhs[]) {
  need_args(nrhs, 1, 1, "object_info");
  bool found;
  auto it = find(prhs[0], "h", "object", false, found);
  const Raw r = raw_of(prhs[0], "h", "object");
  plhs[0] = make_struct({{"class", to_mx(std::string(found ? class_name(it->second->type()) : ""))},
                         {"id", to_mx(r.id)},
                         {"live", mxCreateLogicalScalar(found)}});
}

void cmd_objects(int, mxArray* plhs[], int nrhs, const mxArray*[]) {
  need_args(nrhs, 0, 0, "objects");
  plhs[0] = to_mx(static_cast<double>(live_objects()));
}

}  // namespace

}  // namespace motionlab_mex

MOTIONLAB_MEX_COMMAND("object_delete", motionlab_mex::cmd_object_delete)
MOTIONLAB_MEX_COMMAND("object_release", motionlab_mex::cmd_object_release)
MOTIONLAB_MEX_COMMAND("object_info", motionlab_mex::cmd_object_info)
MOTIONLAB_MEX_COMMAND("objects", motionlab_mex::cmd_objects)
