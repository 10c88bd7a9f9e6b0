// SPDX-License-Identifier: Apache-2.0
#include "base/mesh_attributes.h"

#include <cmath>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::base {
namespace {

Status CheckPolygons(const std::vector<uint32_t>& sizes, const uint32_t* triangles,
                     size_t num_triangles) {
  if (sizes.empty()) return OkStatus();
  size_t first = 0;
  for (size_t p = 0; p < sizes.size(); ++p) {
    const uint32_t n = sizes[p];
    if (n < 3) {
      return InvalidArgument("polygon " + std::to_string(p) + " has " + std::to_string(n) +
                             " corners (at least 3)");
    }
    if (n - 2 > num_triangles - first) {
      return InvalidArgument("polygon sizes cover more than the " + std::to_string(num_triangles) +
                             " triangles (polygon " + std::to_string(p) + ")");
    }
    // Triangle k of the fan is (c0, c(k+1), c(k+2)): same apex, and it starts where the
    // triangle before it ended.
    for (uint32_t k = 1; k < n - 2; ++k) {
      const uint32_t* previous = triangles + 3 * (first + k - 1);
      const uint32_t* current = previous + 3;
      if (current[0] != previous[0] || current[1] != previous[2]) {
        return InvalidArgument(
            "polygon " + std::to_string(p) + ": triangle " + std::to_string(first + k) +
            " does not continue the fan of the polygon's first triangle " + std::to_string(first));
      }
    }
    first += n - 2;
  }
  if (first != num_triangles) {
    return InvalidArgument("polygon sizes cover " + std::to_string(first) + " of the " +
                           std::to_string(num_triangles) + " triangles");
  }
  return OkStatus();
}

Status CheckLabels(const char* what, const std::vector<uint32_t>& labels,
                   const std::vector<std::string>& names, size_t num_triangles) {
  for (size_t i = 0; i < names.size(); ++i) {
    if (!IsValidLabelName(names[i])) {
      return InvalidArgument(std::string(what) + " name " + std::to_string(i) +
                             " holds a control byte");
    }
  }
  if (labels.empty()) return OkStatus();
  if (labels.size() != num_triangles) {
    return InvalidArgument(std::string(what) + " labels: " + std::to_string(labels.size()) +
                           " for " + std::to_string(num_triangles) + " triangles");
  }
  for (size_t t = 0; t < labels.size(); ++t) {
    if (labels[t] >= names.size()) {
      return InvalidArgument("triangle " + std::to_string(t) + ": " + what + " " +
                             std::to_string(labels[t]) + " out of range (" +
                             std::to_string(names.size()) + " names)");
    }
  }
  return OkStatus();
}

Status CheckTexcoords(const MeshAttributes& a, size_t num_triangles) {
  if (a.texcoord_indices.empty() && a.texcoords.empty()) return OkStatus();
  if (a.texcoords.size() % 2 != 0) {
    return InvalidArgument("texcoords hold " + std::to_string(a.texcoords.size()) +
                           " floats, not pairs");
  }
  if (a.texcoords.empty() || a.texcoord_indices.size() != 3 * num_triangles) {
    return InvalidArgument("texcoord_indices: " + std::to_string(a.texcoord_indices.size()) +
                           " indices for " + std::to_string(num_triangles) + " triangles and " +
                           std::to_string(a.texcoords.size() / 2) +
                           " texture coordinates (3 per triangle, and at least one coordinate)");
  }
  for (size_t i = 0; i < a.texcoords.size(); ++i) {
    if (!std::isfinite(a.texcoords[i])) {
      return InvalidArgument("texture coordinate " + std::to_string(i / 2) + " is not finite");
    }
  }
  const size_t count = a.texcoords.size() / 2;
  for (size_t c = 0; c < a.texcoord_indices.size(); ++c) {
    if (a.texcoord_indices[c] >= count) {
      return InvalidArgument("triangle " + std::to_string(c / 3) + ", corner " +
                             std::to_string(c % 3) + ": texture coordinate index " +
                             std::to_string(a.texcoord_indices[c]) + " out of range (" +
                             std::to_string(count) + ")");
    }
  }
  return OkStatus();
}

Status CheckColors(const MeshAttributes& a, uint32_t num_vertices) {
  if (a.colors.empty() && a.color_channels == 0) return OkStatus();
  if (a.color_channels != 3 && a.color_channels != 4) {
    return InvalidArgument("color_channels is " + std::to_string(a.color_channels) +
                           " (3 or 4 with colours, 0 without)");
  }
  if (a.colors.size() != size_t{num_vertices} * a.color_channels) {
    return InvalidArgument("colors hold " + std::to_string(a.colors.size()) + " floats for " +
                           std::to_string(num_vertices) + " vertices x " +
                           std::to_string(a.color_channels) + " channels");
  }
  for (size_t i = 0; i < a.colors.size(); ++i) {
    if (!(a.colors[i] >= 0.0f && a.colors[i] <= 1.0f)) {
      return InvalidArgument("vertex " + std::to_string(i / a.color_channels) +
                             ": colour channel " + std::to_string(i % a.color_channels) +
                             " is outside [0, 1]");
    }
  }
  return OkStatus();
}

}  // namespace

bool IsValidLabelName(const std::string& name) {
  for (const char ch : name) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7F) return false;
  }
  return true;
}

Status CheckMeshAttributes(const MeshAttributes& attributes, uint32_t num_vertices,
                           const uint32_t* triangles, size_t num_triangles) {
  DDC_RETURN_IF_ERROR(CheckPolygons(attributes.polygon_sizes, triangles, num_triangles));
  DDC_RETURN_IF_ERROR(CheckTexcoords(attributes, num_triangles));
  DDC_RETURN_IF_ERROR(CheckColors(attributes, num_vertices));
  DDC_RETURN_IF_ERROR(
      CheckLabels("group", attributes.face_groups, attributes.group_names, num_triangles));
  DDC_RETURN_IF_ERROR(
      CheckLabels("material", attributes.face_materials, attributes.material_names, num_triangles));
  if (!IsValidLabelName(attributes.material_library)) {
    return InvalidArgument("material library name holds a control byte");
  }
  return OkStatus();
}

void PolygonCorners(const uint32_t* triangles, size_t first_triangle, uint32_t size,
                    std::vector<uint32_t>* corners) {
  corners->clear();
  const uint32_t* fan = triangles + 3 * first_triangle;
  corners->push_back(fan[0]);
  corners->push_back(fan[1]);
  for (uint32_t k = 0; k + 2 < size; ++k) corners->push_back(fan[3 * k + 2]);
}

}  // namespace ddc::base
