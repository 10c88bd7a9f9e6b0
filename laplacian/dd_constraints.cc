// SPDX-License-Identifier: Apache-2.0
#include "laplacian/dd_constraints.h"

#include <algorithm>
#include <cmath>

namespace ddc::laplacian::internal {

UnitSumConstraints UnitSumConstraints::Of(const MeshTopology& topology) {
  UnitSumConstraints c;
  c.row_of_vertex.assign(topology.num_vertices(), MeshTopology::kNone);
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    if (topology.degree(v) == 0) continue;
    c.row_of_vertex[v] = static_cast<uint32_t>(c.vertex_of_row.size());
    c.vertex_of_row.push_back(v);
  }
  return c;
}

Eigen::VectorXd ApplyG(const MeshTopology& topology, const UnitSumConstraints& c,
                       const Eigen::VectorXd& w) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(c.rows());
  for (uint32_t e = 0; e < topology.num_edges(); ++e) {
    out[c.row_of_vertex[topology.edge(e)[0]]] += w[e];
    out[c.row_of_vertex[topology.edge(e)[1]]] += w[e];
  }
  return out;
}

Eigen::VectorXd ApplyGt(const MeshTopology& topology, const UnitSumConstraints& c,
                        const Eigen::VectorXd& mu) {
  Eigen::VectorXd out(topology.num_edges());
  for (uint32_t e = 0; e < topology.num_edges(); ++e) {
    out[e] = mu[c.row_of_vertex[topology.edge(e)[0]]] + mu[c.row_of_vertex[topology.edge(e)[1]]];
  }
  return out;
}

double MaxUnitSumError(const MeshTopology& topology, const UnitSumConstraints& c,
                       const Eigen::VectorXd& w) {
  const Eigen::VectorXd sums = ApplyG(topology, c, w);
  double worst = 0.0;
  for (Eigen::Index r = 0; r < sums.size(); ++r) worst = std::max(worst, std::abs(sums[r] - 1.0));
  return worst;
}

size_t DataHessianLowerEntries(const MeshTopology& topology) {
  size_t count = 0;
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    const size_t deg = topology.degree(v);
    count += deg * (deg + 1) / 2;
  }
  return count;
}

Eigen::SparseMatrix<double> DataHessianLower(const MeshTopology& topology,
                                             const Eigen::MatrixXd& data, double scale) {
  using SpMat = Eigen::SparseMatrix<double>;
  const uint32_t E = topology.num_edges();
  const auto& off = topology.ring_offsets();
  const auto& nbr = topology.ring_neighbors();
  const auto& ring_edges = topology.ring_edges();

  // Pattern: column e = (i, j) holds e and the edges f > e around i or around j. Counted
  // first so the matrix is allocated once at its final size.
  SpMat h(E, E);
  auto later_edges_around = [&](uint32_t v, uint32_t e) {
    uint32_t n = 0;
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) n += ring_edges[s] > e;
    return n;
  };
  std::vector<int> outer(size_t{E} + 1, 0);
  for (uint32_t e = 0; e < E; ++e) {
    const auto& [i, j] = topology.edge(e);
    outer[e + 1] =
        outer[e] + 1 + static_cast<int>(later_edges_around(i, e) + later_edges_around(j, e));
  }
  h.resizeNonZeros(outer[E]);
  std::copy(outer.begin(), outer.end(), h.outerIndexPtr());
  std::vector<int>().swap(outer);
  int* inner = h.innerIndexPtr();
  for (uint32_t e = 0; e < E; ++e) {
    int* out = inner + h.outerIndexPtr()[e];
    int* begin = out;
    *out++ = static_cast<int>(e);
    for (uint32_t v : topology.edge(e)) {
      for (uint32_t s = off[v]; s < off[v + 1]; ++s) {
        if (ring_edges[s] > e) *out++ = static_cast<int>(ring_edges[s]);
      }
    }
    std::sort(begin, out);
  }
  std::fill(h.valuePtr(), h.valuePtr() + h.nonZeros(), 0.0);

  // Values, vertex by vertex: the Gram matrix of the ring's difference vectors.
  const double inv_scale = 1.0 / scale;
  Eigen::MatrixXd d, gram;
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    const uint32_t deg = topology.degree(v);
    if (deg == 0) continue;
    d.resize(data.cols(), deg);
    for (uint32_t a = 0; a < deg; ++a)
      d.col(a) = (data.row(nbr[off[v] + a]) - data.row(v)).transpose();
    gram.noalias() = d.transpose() * d;
    for (uint32_t a = 0; a < deg; ++a) {
      for (uint32_t b = 0; b < deg; ++b) {
        const int ea = static_cast<int>(ring_edges[off[v] + a]);
        const int eb = static_cast<int>(ring_edges[off[v] + b]);
        if (eb < ea) continue;
        const int* col_begin = inner + h.outerIndexPtr()[ea];
        const int* col_end = inner + h.outerIndexPtr()[ea + 1];
        const int* at = std::lower_bound(col_begin, col_end, eb);
        h.valuePtr()[at - inner] += gram(a, b) * inv_scale;
      }
    }
  }
  return h;
}

}  // namespace ddc::laplacian::internal
