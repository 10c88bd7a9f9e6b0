// SPDX-License-Identifier: Apache-2.0
// Reading glTF accessors: strided buffer views, sparse substitution and normalized integers
// (glTF 2.0 section 3.6 and 3.11), every range checked against its buffer first.
#include <cstring>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "mesh/gltf_internal.h"

namespace ddc::mesh {
namespace {

// Where `count` elements of `element_bytes` bytes start in a buffer view, checked.
Result<const unsigned char*> ViewRange(const tinygltf::Model& model, int view_index,
                                       size_t byte_offset, size_t count, size_t stride,
                                       size_t element_bytes, const std::string& what) {
  if (view_index < 0 || static_cast<size_t>(view_index) >= model.bufferViews.size()) {
    return InvalidArgument(what + ": buffer view " + std::to_string(view_index) +
                           " does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[view_index];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    return InvalidArgument(what + ": buffer view " + std::to_string(view_index) +
                           " names a missing buffer");
  }
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const size_t needed = count == 0 ? 0 : byte_offset + (count - 1) * stride + element_bytes;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
      needed > view.byteLength) {
    return InvalidArgument(what + ": buffer view " + std::to_string(view_index) +
                           " is out of its buffer or too short for the accessor");
  }
  return data.data() + view.byteOffset + byte_offset;
}

double ComponentAsDouble(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = static_cast<int8_t>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    default: {  // UNSIGNED_INT (checked by the caller)
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

bool KnownComponentType(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_FLOAT || type == TINYGLTF_COMPONENT_TYPE_BYTE ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Every accessor element as double, sparse substitution applied.
Result<std::vector<double>> ReadAccessor(const tinygltf::Model& model, int index,
                                         const std::string& what_use) {
  const std::string what = what_use + " (accessor " + std::to_string(index) + ")";
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    return InvalidArgument(what + ": no such accessor");
  }
  const tinygltf::Accessor& accessor = model.accessors[index];
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
  if (components <= 0 || !KnownComponentType(accessor.componentType)) {
    return InvalidArgument(what + ": unsupported type or component type");
  }
  const size_t component_bytes =
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
  const size_t element_bytes = component_bytes * components;
  std::vector<double> values;
  try {
    values.assign(accessor.count * components, 0.0);
  } catch (const std::bad_alloc&) {
    return OutOfMemory(what + ": cannot allocate " + std::to_string(accessor.count) + " elements");
  }
  if (accessor.bufferView >= 0) {
    if (static_cast<size_t>(accessor.bufferView) >= model.bufferViews.size()) {
      return InvalidArgument(what + ": buffer view does not exist");
    }
    const int stride_or_error = accessor.ByteStride(model.bufferViews[accessor.bufferView]);
    if (stride_or_error <= 0) return InvalidArgument(what + ": bad byte stride");
    const size_t stride = static_cast<size_t>(stride_or_error);
    const Result<const unsigned char*> base =
        ViewRange(model, accessor.bufferView, accessor.byteOffset, accessor.count, stride,
                  element_bytes, what);
    if (!base.ok()) return base.status();
    for (size_t i = 0; i < accessor.count; ++i) {
      for (int c = 0; c < components; ++c) {
        values[i * components + c] =
            ComponentAsDouble(base.value() + i * stride + c * component_bytes,
                              accessor.componentType, accessor.normalized);
      }
    }
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const int index_type = sparse.indices.componentType;
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      return InvalidArgument(what + ": sparse indices of an unsupported component type");
    }
    if (sparse.count < 0) return InvalidArgument(what + ": negative sparse count");
    const size_t n = static_cast<size_t>(sparse.count);
    const size_t index_bytes = tinygltf::GetComponentSizeInBytes(index_type);
    const Result<const unsigned char*> indices =
        ViewRange(model, sparse.indices.bufferView, sparse.indices.byteOffset, n, index_bytes,
                  index_bytes, what + " sparse indices");
    if (!indices.ok()) return indices.status();
    const Result<const unsigned char*> substitutes =
        ViewRange(model, sparse.values.bufferView, sparse.values.byteOffset, n, element_bytes,
                  element_bytes, what + " sparse values");
    if (!substitutes.ok()) return substitutes.status();
    for (size_t k = 0; k < n; ++k) {
      const double target = ComponentAsDouble(indices.value() + k * index_bytes, index_type, false);
      if (target >= static_cast<double>(accessor.count)) {
        return InvalidArgument(what + ": sparse index " + std::to_string(target) + " out of range");
      }
      const size_t element = static_cast<size_t>(target);
      for (int c = 0; c < components; ++c) {
        values[element * components + c] =
            ComponentAsDouble(substitutes.value() + k * element_bytes + c * component_bytes,
                              accessor.componentType, accessor.normalized);
      }
    }
  }
  return values;
}

}  // namespace

Result<std::vector<float>> ReadFloatAccessor(const tinygltf::Model& model, int index,
                                             const std::string& what) {
  Result<std::vector<double>> values = ReadAccessor(model, index, what);
  if (!values.ok()) return values.status();
  return std::vector<float>(values.value().begin(), values.value().end());
}

Result<std::vector<uint32_t>> ReadUintAccessor(const tinygltf::Model& model, int index,
                                               const std::string& what) {
  if (index >= 0 && static_cast<size_t>(index) < model.accessors.size()) {
    const tinygltf::Accessor& accessor = model.accessors[index];
    if (accessor.normalized || accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        accessor.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        accessor.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      return InvalidArgument(what + " (accessor " + std::to_string(index) +
                             "): not an unsigned integer accessor");
    }
  }
  Result<std::vector<double>> values = ReadAccessor(model, index, what);
  if (!values.ok()) return values.status();
  return std::vector<uint32_t>(values.value().begin(), values.value().end());
}

}  // namespace ddc::mesh
