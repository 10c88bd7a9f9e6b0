// SPDX-License-Identifier: Apache-2.0
// numpy arrays in and out of the library's layouts (ddcodec/animation.h): inputs are viewed
// where they are (C-contiguous float32 positions are never copied), outputs own the library's
// vectors (moved into the array's base object, never copied).
#ifndef DDC_PYTHON_SRC_ARRAYS_H_
#define DDC_PYTHON_SRC_ARRAYS_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ddcodec/animation.h"

namespace ddc::python {

// Exactly these dtypes and C order: pybind11 then binds the caller's array itself, no copy.
using PositionsArray = pybind11::array_t<float, pybind11::array::c_style>;
using FacesArray = pybind11::array_t<uint32_t, pybind11::array::c_style>;

// A view of positions (F, V, 3) and faces (T, 3) with `frame_names` (may be null). Throws
// ValueError naming the argument for another shape or a count beyond 32 bits. The arrays
// (and names) must outlive the view.
AnimationView ViewOfArrays(const PositionsArray& positions, const FacesArray& faces,
                           const std::vector<std::string>* frame_names,
                           const char* positions_name = "positions");

// An array of `shape` whose base object owns `values`.
template <typename T>
pybind11::array_t<T> OwningArray(std::vector<T>&& values, std::vector<pybind11::ssize_t> shape) {
  auto* owner = new std::vector<T>(std::move(values));
  const pybind11::capsule base(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return pybind11::array_t<T>(std::move(shape), owner->data(), base);
}

// Frame-major positions as an (F, V, 3) float32 array owning them.
pybind11::array_t<float> PositionsToArray(std::vector<float>&& positions, uint32_t num_frames,
                                          uint32_t num_vertices);
// Triangles as a (T, 3) int32 array (numpy's usual index type). Throws ValueError when an
// index does not fit int32 (more than 2^31 - 1 vertices).
pybind11::array_t<int32_t> FacesToArray(const std::vector<uint32_t>& triangles);

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_ARRAYS_H_
