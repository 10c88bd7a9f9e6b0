// SPDX-License-Identifier: Apache-2.0
#include "mesh/sampled_scene.h"

#include <filesystem>
#include <system_error>
#include <utility>

#include "base/status_builders.h"
#include "mesh/trajectory_weld.h"

namespace ddc::mesh {

Result<AnimationReadResult> SampleScene(const std::string& path, const std::string& label,
                                        SceneGeometry geometry, std::vector<double> times,
                                        const SceneEvaluator& evaluate) {
  const uint64_t num_input = geometry.num_input;
  if (num_input > UINT32_MAX / 4 || times.size() > UINT32_MAX) {
    return InvalidArgument(path + ": too many vertices or frames");
  }
  const uint32_t num_frames = static_cast<uint32_t>(times.size());
  std::vector<float> positions(size_t{num_frames} * num_input * 3);
  for (uint32_t f = 0; f < num_frames; ++f) {
    const Status evaluated = evaluate(times[f], positions.data() + size_t{f} * num_input * 3);
    if (!evaluated.ok()) {
      return InvalidArgument(path + ": " + label + " frame " + std::to_string(f) + ": " +
                             evaluated.message());
    }
  }

  AnimationReadResult result;
  AnimatedMesh& animation = result.animation;
  animation.num_frames = num_frames;
  animation.frame_times = std::move(times);
  result.welded_vertex_of_input =
      WeldByTrajectory(positions, static_cast<uint32_t>(num_input), num_frames,
                       &animation.num_vertices, &animation.positions);
  animation.triangles.reserve(geometry.triangles.size());
  for (const uint32_t index : geometry.triangles) {
    animation.triangles.push_back(result.welded_vertex_of_input[index]);
  }
  result.face_group = std::move(geometry.face_group);
  Result<MeshReport> report = AnalyzeAnimation(animation);
  if (!report.ok()) {
    return InvalidArgument(path +
                           ": the sampled animation is not valid: " + report.status().message());
  }
  result.report = report.value();
  std::error_code ec;
  result.report.bytes_read = std::filesystem::file_size(path, ec);
  return result;
}

}  // namespace ddc::mesh
