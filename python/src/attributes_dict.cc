// SPDX-License-Identifier: Apache-2.0
#include "attributes_dict.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arrays.h"

namespace py = pybind11;

namespace ddc::python {
namespace {

constexpr const char* kKeys[] = {"polygon_sizes",  "texcoords",      "texcoord_indices",
                                 "colors",         "face_groups",    "group_names",
                                 "face_materials", "material_names", "material_library"};

[[noreturn]] void ThrowValue(const std::string& key, const std::string& what) {
  throw py::value_error("attributes: " + key + ": " + what);
}

// The values of d[key] (absent or None: empty) as a C-ordered array of T with `columns`
// columns (0: one dimension); an empty array of any shape is empty. Sets *rows_width to the
// second dimension when columns is -1 (colours: 3 or 4, checked by the library).
template <typename T>
std::vector<T> Values(const py::dict& d, const char* key, int columns, uint32_t* width = nullptr) {
  if (!d.contains(key) || d[key].is_none()) return {};
  const auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(d[key]);
  if (!a) ThrowValue(key, "expected an array of numbers");
  if (a.size() == 0) return {};
  const bool shaped = columns == 0  ? a.ndim() == 1
                      : columns < 0 ? a.ndim() == 2
                                    : a.ndim() == 2 && a.shape(1) == columns;
  if (!shaped) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
    got += a.ndim() == 1 ? ",)" : ")";
    const std::string expected = columns == 0  ? "(n,)"
                                 : columns < 0 ? "(n, channels)"
                                               : "(n, " + std::to_string(columns) + ")";
    ThrowValue(key, "expected shape " + expected + ", got " + got);
  }
  if (width != nullptr) *width = static_cast<uint32_t>(a.shape(1));
  return std::vector<T>(a.data(), a.data() + a.size());
}

std::vector<std::string> Names(const py::dict& d, const char* key) {
  if (!d.contains(key) || d[key].is_none()) return {};
  std::vector<std::string> names;
  for (const py::handle name : d[key]) {
    if (!py::isinstance<py::str>(name)) ThrowValue(key, "expected a list of str");
    names.push_back(name.cast<std::string>());
  }
  return names;
}

}  // namespace

py::dict AttributesDict(MeshAttributes&& a) {
  const auto count = [](size_t size, size_t width) {
    return static_cast<py::ssize_t>(width == 0 ? 0 : size / width);
  };
  const size_t channels = a.color_channels;
  py::dict d;
  d["polygon_sizes"] = OwningArray(std::move(a.polygon_sizes), {count(a.polygon_sizes.size(), 1)});
  d["texcoords"] = OwningArray(std::move(a.texcoords), {count(a.texcoords.size(), 2), 2});
  d["texcoord_indices"] =
      OwningArray(std::move(a.texcoord_indices), {count(a.texcoord_indices.size(), 3), 3});
  d["colors"] = OwningArray(std::move(a.colors),
                            {count(a.colors.size(), channels), static_cast<py::ssize_t>(channels)});
  d["face_groups"] = OwningArray(std::move(a.face_groups), {count(a.face_groups.size(), 1)});
  d["group_names"] = a.group_names;
  d["face_materials"] =
      OwningArray(std::move(a.face_materials), {count(a.face_materials.size(), 1)});
  d["material_names"] = a.material_names;
  d["material_library"] = a.material_library;
  return d;
}

MeshAttributes AttributesOf(const py::object& attributes) {
  MeshAttributes a;
  if (attributes.is_none()) return a;
  if (!py::isinstance<py::dict>(attributes)) {
    throw py::type_error("attributes: expected a dict or None");
  }
  const auto d = attributes.cast<py::dict>();
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    bool known = false;
    for (const char* k : kKeys) known = known || key == k;
    if (!known) ThrowValue(key, "not an attribute (ddcodec/mesh_attributes.h names them)");
  }
  a.polygon_sizes = Values<uint32_t>(d, "polygon_sizes", 0);
  a.texcoords = Values<float>(d, "texcoords", 2);
  a.texcoord_indices = Values<uint32_t>(d, "texcoord_indices", 3);
  a.colors = Values<float>(d, "colors", -1, &a.color_channels);
  a.face_groups = Values<uint32_t>(d, "face_groups", 0);
  a.group_names = Names(d, "group_names");
  a.face_materials = Values<uint32_t>(d, "face_materials", 0);
  a.material_names = Names(d, "material_names");
  if (d.contains("material_library") && !d["material_library"].is_none()) {
    if (!py::isinstance<py::str>(d["material_library"])) {
      ThrowValue("material_library", "expected str");
    }
    a.material_library = d["material_library"].cast<std::string>();
  }
  return a;
}

}  // namespace ddc::python
