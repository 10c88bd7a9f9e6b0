// SPDX-License-Identifier: Apache-2.0
// ddc::MeshAttributes (ddcodec/mesh_attributes.h) to and from the Python dict that carries
// them: keys are the C++ field names, arrays uint32 for indices and float32 for values.
#ifndef DDC_PYTHON_SRC_ATTRIBUTES_DICT_H_
#define DDC_PYTHON_SRC_ATTRIBUTES_DICT_H_

#include <pybind11/pybind11.h>

#include "ddcodec/mesh_attributes.h"

namespace ddc::python {

// The dict: polygon_sizes (P,), texcoords (N, 2), texcoord_indices (T, 3), colors (V, C),
// face_groups (T,), face_materials (T,) as numpy arrays owning the vectors (empty arrays of
// those shapes for what is missing), group_names and material_names as lists of str,
// material_library as str.
pybind11::dict AttributesDict(MeshAttributes&& attributes);

// The inverse: None is no attributes; a dict may leave keys out (empty). Arrays are converted
// to the field's dtype (ddcodec/_arguments.py has already checked kinds and signs); throws
// ValueError "attributes: <key>: ..." for a wrong shape and TypeError for a wrong type. The
// attributes' contract (sizes against the mesh, indices in range, colours in [0, 1]) is left to
// ValidateAnimation, which every library call taking them runs.
MeshAttributes AttributesOf(const pybind11::object& attributes);

}  // namespace ddc::python

#endif  // DDC_PYTHON_SRC_ATTRIBUTES_DICT_H_
