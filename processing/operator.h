// SPDX-License-Identifier: Apache-2.0
// The operator every processing task starts from: a MeshTopology, positions as Eigen
// matrices, and L of the requested kind (geometric, or DD fitted on given data), with its
// scale s = mean_i |L(i, i)| (ddcodec/processing.h, thesis §6.2.2).
#ifndef DDC_PROCESSING_OPERATOR_H_
#define DDC_PROCESSING_OPERATOR_H_

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "base/status_builders.h"
#include "ddcodec/processing.h"
#include "ddcodec/status.h"
#include "laplacian/mesh_topology.h"
#include "laplacian/operators.h"

namespace ddc::processing {

using SpMat = Eigen::SparseMatrix<double>;

// positions (3 per vertex) as a V x 3 matrix, and back.
Eigen::MatrixXd ToMatrix(const std::vector<double>& positions, uint32_t num_vertices);
std::vector<double> FromMatrix(const Eigen::MatrixXd& positions);

struct Operator {
  SpMat L;                 // V x V, operators.h's convention
  double scale = 1.0;      // mean_i |L(i, i)| over non-isolated vertices (1 if none)
  bool symmetric = false;  // by construction
};

// L of options.kind. Geometric kinds are built on `positions` (V x 3). DD kinds are fitted
// on options.dd_training_frames when non-empty (V x 3n), else on `dd_data` (V x k; when null,
// on `positions`). Errors: kInvalidArgument (not IsProcessingLaplacian, bad sizes, negative
// ridge), the DD fit's errors.
Result<Operator> BuildOperator(const LaplacianOptions& options,
                               const laplacian::MeshTopology& topology,
                               const Eigen::MatrixXd& positions,
                               const Eigen::MatrixXd* dd_data = nullptr);

// Checks mesh (ValidateMesh) and builds its topology.
Result<laplacian::MeshTopology> TopologyOf(const TriangleMesh& mesh);

// Runs body, mapping std::bad_alloc to kResourceExhausted (the API boundary).
template <typename F>
auto GuardAlloc(const char* what, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return OutOfMemory(std::string("out of memory in ") + what);
  }
}

}  // namespace ddc::processing

#endif  // DDC_PROCESSING_OPERATOR_H_
