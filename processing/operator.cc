// SPDX-License-Identifier: Apache-2.0
#include "processing/operator.h"

#include <cmath>
#include <string>

#include "base/status_macros.h"
#include "laplacian/dd_fit.h"

namespace ddc::processing {

Eigen::MatrixXd ToMatrix(const std::vector<double>& positions, uint32_t num_vertices) {
  Eigen::MatrixXd x(num_vertices, 3);
  for (uint32_t v = 0; v < num_vertices; ++v) {
    for (int k = 0; k < 3; ++k) x(v, k) = positions[size_t{v} * 3 + k];
  }
  return x;
}

std::vector<double> FromMatrix(const Eigen::MatrixXd& positions) {
  std::vector<double> out(static_cast<size_t>(positions.rows()) * 3);
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    for (int k = 0; k < 3; ++k) out[static_cast<size_t>(v) * 3 + k] = positions(v, k);
  }
  return out;
}

Result<laplacian::MeshTopology> TopologyOf(const TriangleMesh& mesh) {
  DDC_RETURN_IF_ERROR(ValidateMesh(mesh));
  return laplacian::MeshTopology::Build(mesh.num_vertices, mesh.triangles);
}

Result<Operator> BuildOperator(const LaplacianOptions& options,
                               const laplacian::MeshTopology& topology,
                               const Eigen::MatrixXd& positions, const Eigen::MatrixXd* dd_data) {
  const uint32_t n = topology.num_vertices();
  Operator op;
  const LaplacianKind kind = options.kind;
  DDC_FAIL_IF(!IsProcessingLaplacian(kind), kInvalidArgument,
              std::string("Laplacian kind ") + LaplacianKindName(kind) + " (" +
                  std::to_string(static_cast<int>(kind)) + ") is not a processing kind (valid: " +
                  LaplacianKindNames(IsProcessingLaplacian) + ")");
  if (kind == LaplacianKind::kDd || kind == LaplacianKind::kDdAsymmetric) {
    DDC_FAIL_IF(!(options.dd_ridge >= 0.0) || !std::isfinite(options.dd_ridge), kInvalidArgument,
                "dd_ridge must be finite and >= 0");
    Eigen::MatrixXd training;
    const Eigen::MatrixXd* data = dd_data != nullptr ? dd_data : &positions;
    if (!options.dd_training_frames.empty()) {
      const size_t per_frame = size_t{n} * 3;
      DDC_FAIL_IF(options.dd_training_frames.size() % per_frame != 0, kInvalidArgument,
                  "dd_training_frames holds " + std::to_string(options.dd_training_frames.size()) +
                      " values, not a multiple of 3 x " + std::to_string(n));
      const size_t frames = options.dd_training_frames.size() / per_frame;
      DDC_FAIL_IF(frames > 100000, kInvalidArgument, "more than 100000 DD training frames");
      training.resize(n, static_cast<Eigen::Index>(3 * frames));
      for (size_t f = 0; f < frames; ++f) {
        for (uint32_t v = 0; v < n; ++v) {
          for (int k = 0; k < 3; ++k) {
            const double value = options.dd_training_frames[f * per_frame + size_t{v} * 3 + k];
            DDC_FAIL_IF(!std::isfinite(value), kInvalidArgument,
                        "dd_training_frames holds a non-finite value");
            training(v, static_cast<Eigen::Index>(3 * f + k)) = value;
          }
        }
      }
      data = &training;
    }
    laplacian::DdFitOptions fit_options;
    fit_options.ridge = options.dd_ridge;
    if (kind == LaplacianKind::kDd) {
      DDC_ASSIGN_OR_RETURN(laplacian::DdFit fit,
                           laplacian::FitSymmetricDd(topology, *data, fit_options));
      op.L = std::move(fit.laplacian);
      op.symmetric = true;
    } else {
      DDC_ASSIGN_OR_RETURN(laplacian::DdAsymmetricFit fit,
                           laplacian::FitAsymmetricDd(topology, *data, fit_options));
      op.L = std::move(fit.laplacian);
    }
  } else {
    DDC_ASSIGN_OR_RETURN(op.L, laplacian::BuildLaplacian(kind, topology, positions));
    op.symmetric = IsSymmetricLaplacian(kind);
  }
  double sum = 0.0;
  uint32_t count = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (topology.is_isolated(v)) continue;
    sum += std::abs(op.L.coeff(v, v));
    ++count;
  }
  op.scale = count > 0 && sum > 0.0 ? sum / count : 1.0;
  return op;
}

}  // namespace ddc::processing
