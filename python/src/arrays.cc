// SPDX-License-Identifier: Apache-2.0
#include "arrays.h"

#include <limits>
#include <string>

namespace py = pybind11;

namespace ddc::python {
namespace {

std::string ShapeText(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    text += (i ? ", " : "") + std::to_string(a.shape(i));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

uint32_t CountOrThrow(py::ssize_t n, const char* what) {
  if (n > static_cast<py::ssize_t>(std::numeric_limits<uint32_t>::max())) {
    throw py::value_error(std::string(what) + ": " + std::to_string(n) +
                          " is more than the 2^32 - 1 the format allows");
  }
  return static_cast<uint32_t>(n);
}

}  // namespace

AnimationView ViewOfArrays(const PositionsArray& positions, const FacesArray& faces,
                           const std::vector<std::string>* frame_names,
                           const char* positions_name) {
  if (positions.ndim() != 3 || positions.shape(2) != 3) {
    throw py::value_error(std::string(positions_name) +
                          ": expected shape (frames, vertices, 3), got " + ShapeText(positions));
  }
  if (faces.ndim() != 2 || faces.shape(1) != 3) {
    throw py::value_error("faces: expected shape (triangles, 3), got " + ShapeText(faces));
  }
  AnimationView view;
  view.num_frames = CountOrThrow(positions.shape(0), "frames");
  view.num_vertices = CountOrThrow(positions.shape(1), "vertices");
  view.positions = positions.data();
  view.num_triangles = static_cast<size_t>(faces.shape(0));
  view.triangles = faces.data();
  view.frame_names = frame_names;
  return view;
}

py::array_t<float> PositionsToArray(std::vector<float>&& positions, uint32_t num_frames,
                                    uint32_t num_vertices) {
  return OwningArray(std::move(positions), {py::ssize_t{num_frames}, py::ssize_t{num_vertices}, 3});
}

py::array_t<int32_t> FacesToArray(const std::vector<uint32_t>& triangles) {
  std::vector<int32_t> faces(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (triangles[i] > static_cast<uint32_t>(std::numeric_limits<int32_t>::max())) {
      throw py::value_error("vertex index " + std::to_string(triangles[i]) +
                            " does not fit the int32 faces array");
    }
    faces[i] = static_cast<int32_t>(triangles[i]);
  }
  const auto rows = static_cast<py::ssize_t>(faces.size() / 3);
  return OwningArray(std::move(faces), {rows, 3});
}

}  // namespace ddc::python
