// SPDX-License-Identifier: Apache-2.0
// tinygltf's implementation, compiled here (with the layers' hidden visibility) instead of
// linked from libtinygltf.so: libdraco.so exports another tinygltf version under the same
// symbol names, and the dynamic linker would mix the two.
#define TINYGLTF_IMPLEMENTATION
#include "mesh/gltf_internal.h"
