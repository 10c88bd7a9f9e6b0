// SPDX-License-Identifier: Apache-2.0
// A pybind11 class for a plain options struct whose fields keep their C++ names, plus the tuple
// `_fields` of those names in declaration order: the Python package takes its keyword
// arguments from it, so a field added here is a keyword there.
#ifndef DDC_PYTHON_SRC_STRUCT_BINDING_H_
#define DDC_PYTHON_SRC_STRUCT_BINDING_H_

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

namespace ddc::python {

template <typename Struct>
class StructBinding {
 public:
  StructBinding(pybind11::module_& m, const char* name, const char* doc) : class_(m, name, doc) {
    class_.def(pybind11::init<>());
  }

  template <typename Member>
  StructBinding& Field(const char* name, Member Struct::*member, const char* doc) {
    class_.def_readwrite(name, member, doc);
    names_.emplace_back(name);
    return *this;
  }

  // A field shown to Python as another type (an enum as its name).
  template <typename Getter, typename Setter>
  StructBinding& Property(const char* name, Getter get, Setter set, const char* doc) {
    class_.def_property(name, get, set, doc);
    names_.emplace_back(name);
    return *this;
  }

  pybind11::class_<Struct>& Finish() {
    pybind11::tuple fields(names_.size());
    for (size_t i = 0; i < names_.size(); ++i) fields[i] = pybind11::str(names_[i]);
    class_.attr("_fields") = fields;
    class_.def(
        "__repr__",
        [names = names_, type = std::string(class_.attr("__name__").template cast<std::string>())](
            const pybind11::object& self) {
          std::string text = type + "(";
          for (size_t i = 0; i < names.size(); ++i) {
            text += (i ? ", " : "") + names[i] + "=" +
                    pybind11::repr(self.attr(names[i].c_str())).template cast<std::string>();
          }
          return text + ")";
        });
    return class_;
  }

 private:
  pybind11::class_<Struct> class_;
  std::vector<std::string> names_;
};

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_STRUCT_BINDING_H_
