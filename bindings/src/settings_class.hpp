#pragma once
/// @file settings_class.hpp  How a plain C++ settings struct becomes a Python class (ForceSettings,
/// PropagationSettings, ...): readable and writable attributes, choices as their names (parsed
/// with the enum's one name table, core/name_table.hpp), a keyword constructor that sets the same
/// attributes, and __repr__ (and __eq__ where every attribute compares) over those attributes.
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "satforge/core/name_table.hpp"

namespace satforge::python {
namespace py = pybind11;

/// A bound settings struct T; each attribute is declared once (value, choice or property) and
/// finish() adds __init__(**attributes), __repr__ and optionally __eq__ over the declared ones.
template <class T>
class settings_class {
 public:
  settings_class(py::handle scope, const char* name, const char* doc) : m_class(scope, name, doc), m_name(name) {}

  /// A plain member (number, bool, str, list, or another bound settings class).
  template <class M>
  settings_class& value(const char* name, M T::*member, const char* doc) {
    m_class.def_readwrite(name, member, doc);
    m_fields.emplace_back(name);
    return *this;
  }

  /// An enum member read and written as its name (`table`'s names; unknown names raise
  /// InvalidInputError "<key>: value 'x' is not ..." with the table's did-you-mean and "expected
  /// one of" text; key: the attribute's name unless given).
  template <class Enum, std::size_t N, std::size_t A>
  settings_class& choice(const char* name, Enum T::*member, const name_table<Enum, N, A>& table, const char* doc,
                         const char* key = nullptr) {
    const auto* t = &table;
    const char* context = key != nullptr ? key : name;
    return property(
        name, [member, t](const T& s) { return std::string(t->to_string(s.*member)); },
        [member, t, context](T& s, const std::string& text) { s.*member = t->parse(text, context); }, doc);
  }

  /// An attribute with its own getter and setter (a converted member).
  template <class Get, class Set>
  settings_class& property(const char* name, Get&& get, Set&& set, const char* doc) {
    m_class.def_property(name, std::forward<Get>(get), std::forward<Set>(set), doc);
    m_fields.emplace_back(name);
    return *this;
  }

  /// Adds the keyword constructor (every attribute optional, defaults those of T{}), __repr__
  /// and, when `equality`, __eq__ (equal when every attribute is equal).
  py::class_<T>& finish(bool equality) {
    const std::vector<std::string> fields = m_fields;
    const std::string name = m_name;
    m_class.def(py::init([fields, name](const py::kwargs& attributes) {
                  py::object self = py::cast(T{});
                  for (const auto& [key, value] : attributes) {
                    const std::string k = py::cast<std::string>(key);
                    if (std::find(fields.begin(), fields.end(), k) == fields.end()) {
                      std::vector<std::string_view> candidates(fields.begin(), fields.end());
                      throw py::type_error(name + "(): unexpected keyword argument '" + k + "'" +
                                           did_you_mean(k, candidates) + ": expected " + join_names(candidates));
                    }
                    self.attr(k.c_str()) = value;
                  }
                  return py::cast<T>(self);
                }),
                ("Every attribute may be given by keyword: " + join(fields) + ".").c_str());
    m_class.def("__repr__", [fields, name](const py::object& self) {
      std::string out = name + "(";
      for (std::size_t i = 0; i < fields.size(); ++i)
        out += (i ? ", " : "") + fields[i] + "=" + py::cast<std::string>(py::repr(self.attr(fields[i].c_str())));
      return out + ")";
    });
    if (equality) {
      m_class.def(
          "__eq__",
          [fields](const py::object& a, const py::object& b) {
            if (!py::isinstance(b, py::type::of(a))) return false;
            for (const std::string& f : fields)
              if (!a.attr(f.c_str()).equal(b.attr(f.c_str()))) return false;
            return true;
          },
          py::is_operator());
    }
    return m_class;
  }

 private:
  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  py::class_<T> m_class;
  std::string m_name;
  std::vector<std::string> m_fields;
};

}  // namespace satforge::python
