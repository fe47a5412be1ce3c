// Live core objects behind Octave handle classes (MlGridMap, MlFuzzySystem,
// MlPotentialField, MlLineObstacleField, MlCOA/MlMCOA/MlEMCOA/MlGA).
//
// The registry owns each object under an integer id and a type tag. Octave
// holds the handle [session id] in the hidden property `handle_` of the
// classdef object; the class's delete method frees it. `session` is a
// random number drawn when the registry is made: `clear all`, `clear
// functions` or `clear motionlab_mex` unload the MEX and free the registry
// with every object in it (mexAtExit), and a handle kept from before (an
// object variable that survived `clear functions`) then names an earlier
// session and is a clear error instead of reaching a new object that
// happens to reuse its id. Ids are never reused within a session, so a
// freed handle stays an error too. (Octave 7's `clear mex` leaves this MEX
// loaded; its objects then stay alive.)
//
// Every failure (no handle, a freed or stale one, an object of another
// type) is std::invalid_argument naming the argument, so the gateway
// raises motionlab:invalidArgument; nothing is dereferenced unchecked.
#pragma once

#include <mex.h>

#include <memory>
#include <string>
#include <utility>

namespace motionlab_mex {

enum class ObjectType { grid_map, fuzzy_system, potential_field, line_field, optimizer };

// "MlGridMap", ... (the Octave class; the optimiser tag names its base class).
const char* class_name(ObjectType t);

struct Object {
  virtual ~Object() = default;
  virtual ObjectType type() const = 0;
};

// A core value held as an object: Boxed<PotentialField, ObjectType::potential_field>.
template <class T, ObjectType Tag>
struct Boxed : Object {
  static constexpr ObjectType tag = Tag;
  template <class... A>
  explicit Boxed(A&&... a) : value(std::forward<A>(a)...) {}
  ObjectType type() const override { return Tag; }
  T value;
};

// Stores `o` and returns its handle, a 1x2 double [session id].
mxArray* new_handle(std::unique_ptr<Object> o);

// The classdef object `a` carries a handle (its property `handle_`).
bool is_handle_object(const mxArray* a);

// The live object behind `a`: a handle object or a raw handle [session id].
// Errors, naming `name`: not a handle, a freed or stale handle, or an
// object of another type than `tag`.
Object& get_object(const mxArray* a, ObjectType tag, const char* name);

// The same, shared: a command that calls back into Octave (an optimiser
// running a cost function handle) keeps the object alive through it, even
// if the callback deletes the Octave object.
std::shared_ptr<Object> get_shared(const mxArray* a, ObjectType tag, const char* name);

template <class B>
B& get(const mxArray* a, const char* name) {
  return static_cast<B&>(get_object(a, B::tag, name));
}

// Frees the object: `strict` makes a freed or stale handle an error (the
// command object_delete); otherwise it is ignored and false is returned
// (the classes' delete methods, which also run when Octave clears an
// object whose MEX session has ended).
bool free_handle(const mxArray* a, const char* name, bool strict);

// Number of live objects (of every type), for tests of the life cycle.
size_t live_objects();

}  // namespace motionlab_mex
