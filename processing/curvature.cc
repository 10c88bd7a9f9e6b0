// SPDX-License-Identifier: Apache-2.0
// Mean curvature from differential coordinates (thesis §3.1; Meyer et al. 2003: the
// area-normalized cotangent Laplacian of the positions is -2 H n). See ddcodec/processing.h.
#include <cmath>

#include "base/status_macros.h"
#include "ddcodec/processing.h"
#include "processing/geometry.h"
#include "processing/operator.h"

namespace ddc {

Result<std::vector<double>> EstimateMeanCurvature(const TriangleMesh& mesh,
                                                  const LaplacianOptions& laplacian) {
  return processing::GuardAlloc("EstimateMeanCurvature", [&]() -> Result<std::vector<double>> {
    DDC_ASSIGN_OR_RETURN(const laplacian::MeshTopology topology, processing::TopologyOf(mesh));
    const Eigen::MatrixXd x = processing::ToMatrix(mesh.positions, mesh.num_vertices);
    DDC_ASSIGN_OR_RETURN(const processing::Operator op,
                         processing::BuildOperator(laplacian, topology, x));
    const Eigen::MatrixXd delta = op.L * x;
    const Eigen::MatrixXd normals = processing::AreaWeightedNormals(topology.faces(), x);
    const bool area_normalized = laplacian.kind == LaplacianKind::kCotanArea;
    std::vector<double> h(mesh.num_vertices, 0.0);
    const auto& offsets = topology.ring_offsets();
    const auto& neighbors = topology.ring_neighbors();
    for (uint32_t v = 0; v < mesh.num_vertices; ++v) {
      if (topology.is_isolated(v)) continue;
      double s = 1.0;
      if (!area_normalized) {
        double weight_sum = 0.0, abs_sum = 0.0, length2 = 0.0;
        for (uint32_t slot = offsets[v]; slot < offsets[v + 1]; ++slot) {
          const uint32_t j = neighbors[slot];
          const double w = op.L.coeff(v, j);
          weight_sum += w;
          abs_sum += std::abs(w);
          length2 += (x.row(j) - x.row(v)).squaredNorm();
        }
        length2 /= topology.degree(v);
        s = (weight_sum > 0.0 ? weight_sum : abs_sum) * length2 / 4.0;
      }
      const double magnitude = delta.row(v).norm();
      if (!(s > 0.0) || magnitude == 0.0) continue;
      const double sign = delta.row(v).dot(normals.row(v)) > 0.0 ? -1.0 : 1.0;
      h[v] = sign * magnitude / (2.0 * s);
    }
    return h;
  });
}

}  // namespace ddc
