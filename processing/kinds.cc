// SPDX-License-Identifier: Apache-2.0
// Names, parsing and the plain-type helpers of ddcodec/processing.h.
#include <cmath>
#include <string>

#include "base/status_builders.h"
#include "ddcodec/processing.h"
#include "laplacian/mesh_topology.h"

namespace ddc {
namespace {

constexpr const char* kMethodNames[] = {"iterative", "taubin", "implicit"};
constexpr const char* kInterpolationNames[] = {"linear", "rotation"};

}  // namespace

bool IsProcessingLaplacian(LaplacianKind kind) {
  return IsKnownLaplacian(kind) && kind != LaplacianKind::kMeanValueAverage &&
         kind != LaplacianKind::kCotanAverage;
}

const char* SmoothingMethodName(SmoothingMethod method) {
  const int i = static_cast<int>(method);
  return i >= 0 && i < 3 ? kMethodNames[i] : "unknown";
}

Result<SmoothingMethod> ParseSmoothingMethod(const std::string& name) {
  for (int i = 0; i < 3; ++i) {
    if (name == kMethodNames[i]) return static_cast<SmoothingMethod>(i);
  }
  return InvalidArgument("unknown smoothing method \"" + name + "\" (iterative, taubin, implicit)");
}

const char* DeltaInterpolationName(DeltaInterpolation interpolation) {
  const int i = static_cast<int>(interpolation);
  return i >= 0 && i < 2 ? kInterpolationNames[i] : "unknown";
}

Result<DeltaInterpolation> ParseDeltaInterpolation(const std::string& name) {
  for (int i = 0; i < 2; ++i) {
    if (name == kInterpolationNames[i]) return static_cast<DeltaInterpolation>(i);
  }
  return InvalidArgument("unknown delta interpolation \"" + name + "\" (linear, rotation)");
}

Status ValidateMesh(const TriangleMesh& mesh) {
  if (mesh.num_vertices < 3) {
    return InvalidArgument("mesh has " + std::to_string(mesh.num_vertices) +
                           " vertices (at least 3)");
  }
  if (mesh.num_vertices > laplacian::MeshTopology::kMaxVertices) {
    return InvalidArgument("mesh has more than 2^28 vertices");
  }
  if (mesh.triangles.empty()) return InvalidArgument("mesh has no triangles");
  if (mesh.triangles.size() % 3 != 0) {
    return InvalidArgument("triangle index count " + std::to_string(mesh.triangles.size()) +
                           " is not a multiple of 3");
  }
  if (mesh.triangles.size() / 3 > laplacian::MeshTopology::kMaxFaces) {
    return InvalidArgument("mesh has more than 2^28 triangles");
  }
  if (mesh.positions.size() != size_t{mesh.num_vertices} * 3) {
    return InvalidArgument("positions hold " + std::to_string(mesh.positions.size()) +
                           " values, expected 3 x " + std::to_string(mesh.num_vertices));
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.triangles[t] >= mesh.num_vertices) {
      return InvalidArgument("triangle " + std::to_string(t / 3) + ": vertex index " +
                             std::to_string(mesh.triangles[t]) + " out of range (" +
                             std::to_string(mesh.num_vertices) + " vertices)");
    }
  }
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!std::isfinite(mesh.positions[i])) {
      return InvalidArgument("vertex " + std::to_string(i / 3) + ": coordinate is not finite");
    }
  }
  return OkStatus();
}

TriangleMesh MeshFromFrame(const AnimatedMesh& animation, uint32_t f) {
  TriangleMesh mesh;
  mesh.num_vertices = animation.num_vertices;
  mesh.triangles = animation.triangles;
  const float* xyz = animation.frame(f);
  mesh.positions.assign(xyz, xyz + size_t{animation.num_vertices} * 3);
  return mesh;
}

AnimatedMesh AnimationFromMesh(const TriangleMesh& mesh) {
  AnimatedMesh animation;
  animation.num_vertices = mesh.num_vertices;
  animation.num_frames = 1;
  animation.triangles = mesh.triangles;
  animation.positions.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    animation.positions[i] = static_cast<float>(mesh.positions[i]);
  }
  return animation;
}

}  // namespace ddc
