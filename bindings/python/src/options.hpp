// Keyword arguments into an options struct through its core table
// (core/include/motionlab/option_table.hpp): the binding converts Python
// values to the core's OptionValue and the table does every check, so no
// option name, default or range is written here.
#pragma once

#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "motionlab/option_table.hpp"

namespace motionlab_py {

// A Python value as the table's input; seeds also take numpy Generators and
// SeedSequences (to_seed's rule). Unconvertible values are the table's type error.
motionlab::OptionValue option_value(const motionlab::OptionSpec& spec, pybind11::handle v);
pybind11::object option_object(const motionlab::OptionValue& v);

// The table's specs, published as motionlab._core._option_tables()[owner].
void publish(const std::string& owner, std::vector<motionlab::OptionSpec> specs);
// "Options:" section of a docstring, from the table (kept alive for pybind).
const char* with_options_doc(const std::string& doc, const std::vector<motionlab::OptionSpec>& specs);

template <class O>
std::vector<motionlab::OptionSpec> specs_of(const motionlab::OptionTable<O>& t) {
  std::vector<motionlab::OptionSpec> out;
  for (const auto& f : t.fields()) out.push_back(f.spec);
  return out;
}

// o.name from a Python value through the table; None leaves an optional unset.
template <class O>
void set_option(const motionlab::OptionTable<O>& t, O& o, const std::string& name, pybind11::handle v) {
  const motionlab::OptionSpec& spec = t.spec(name);
  if (v.is_none() && spec.optional) return;
  t.set(o, name, option_value(spec, v));
}

// Every keyword argument through the table, then its rules.
template <class O>
O options_from_kwargs(const motionlab::OptionTable<O>& t, const pybind11::kwargs& kw, O o = {}) {
  for (auto item : kw) set_option(t, o, pybind11::str(item.first), item.second);
  t.validate(o);
  return o;
}

// A named parameter whose default is the table's (so a signature keeps its
// positional order and shows the default, which is written only in the core):
//   m.def("f", [](py::handle tol) {...}, option_arg(ik_option_table(), "tol"));
template <class O>
pybind11::arg_v option_arg(const motionlab::OptionTable<O>& t, const char* name) {
  const auto* f = t.find(name);
  if (f == nullptr || !f->spec.refused.empty()) throw std::logic_error(std::string(name) + ": not in the table");
  auto v = f->get(O{});
  return pybind11::arg_v(name, v ? option_object(*v) : pybind11::none());
}

// The options as a dict (unset optionals as None; resolve them first to show their values).
template <class O>
pybind11::dict options_dict(const motionlab::OptionTable<O>& t, const O& o) {
  pybind11::dict d;
  for (const auto& f : t.fields()) {
    if (!f.spec.refused.empty()) continue;
    auto v = f.get(o);
    d[f.spec.name.c_str()] = v ? option_object(*v) : pybind11::none();
  }
  return d;
}

}  // namespace motionlab_py

namespace motionlab_py {

// The **kwargs of a signature that names its options: whatever lands there
// is not one of them, so it is the table's unknown- or refused-option error
// (the text Octave gives), not pybind's "incompatible function arguments".
template <class O>
void no_other_options(const motionlab::OptionTable<O>& t, const pybind11::kwargs& kw) {
  for (auto item : kw) {
    const std::string name = pybind11::str(item.first);
    t.spec(name);  // unknown or refused: the table's error
    motionlab::option_unknown(t.owner(), name, t.names());
  }
}

// A signature's named options into o through the table, then its rules:
//   set_options(t, o, {{"h", h}, {"eps", eps}});
template <class O>
void set_options(const motionlab::OptionTable<O>& t, O& o,
                 std::initializer_list<std::pair<const char*, pybind11::handle>> given) {
  for (const auto& [name, value] : given) set_option(t, o, name, value);
  t.validate(o);
}

}  // namespace motionlab_py
