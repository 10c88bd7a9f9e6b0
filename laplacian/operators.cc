// SPDX-License-Identifier: Apache-2.0
#include "laplacian/operators.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::laplacian {
namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// Angle quantities at corner p of triangle (p, q, r), with the clamping of operators.h.
struct Corner {
  double cot = 0.0;       // cot of the angle at p
  double tan_half = 0.0;  // tan(angle / 2)
  bool obtuse = false;    // angle > pi / 2
};

Corner CornerAt(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                uint64_t* clamped) {
  Corner out;
  const Eigen::Vector3d u = q - p, v = r - p;
  const double lu = u.norm(), lv = v.norm();
  if (!(lu > 0.0) || !(lv > 0.0)) return out;  // zero-length side: angle counts as 0
  const double dot = u.dot(v);
  const double cross = u.cross(v).norm();
  out.obtuse = dot < 0.0;
  if (cross * kMaxCotangent <= std::abs(dot)) {
    out.cot = dot >= 0.0 ? kMaxCotangent : -kMaxCotangent;
    ++*clamped;
  } else {
    out.cot = dot / cross;
  }
  // tan(a/2) = sin a / (1 + cos a) = |u x v| / (|u||v| + u.v), stable except near a = pi.
  const double denom = lu * lv + dot;
  if (denom * kMaxCotangent <= cross || !(denom > 0.0)) {
    out.tan_half = kMaxCotangent;
    ++*clamped;
  } else {
    out.tan_half = cross / denom;
  }
  return out;
}

Status CheckPositions(const MeshTopology& topology, const Eigen::MatrixXd& positions) {
  if (positions.rows() != static_cast<Eigen::Index>(topology.num_vertices()) ||
      positions.cols() != 3) {
    return InvalidArgument("positions are " + std::to_string(positions.rows()) + "x" +
                           std::to_string(positions.cols()) + ", expected " +
                           std::to_string(topology.num_vertices()) + "x3");
  }
  if (!positions.allFinite()) return InvalidArgument("positions contain a non-finite coordinate");
  return OkStatus();
}

// Slot index of the directed edge a -> b, e being the edge {a, b}.
uint32_t DirectedSlot(const MeshTopology& topology, uint32_t e, uint32_t a) {
  return topology.edge_slots(e)[topology.edge(e)[0] == a ? 0 : 1];
}

// Per-edge sums of the cotangents opposite each edge (c_ij, without the 1/2).
std::vector<double> CotangentSums(const MeshTopology& topology, const Eigen::MatrixXd& x,
                                  OperatorStats* stats) {
  std::vector<double> c(topology.num_edges(), 0.0);
  const auto& faces = topology.faces();
  const auto& face_edges = topology.face_edges();
  for (uint32_t f = 0; f < topology.num_faces(); ++f) {
    const uint32_t* v = &faces[3 * size_t{f}];
    for (int k = 0; k < 3; ++k) {
      // Corner k is opposite side (k+1, k+2), which is face side k+1.
      const Corner corner = CornerAt(x.row(v[k]), x.row(v[(k + 1) % 3]), x.row(v[(k + 2) % 3]),
                                     &stats->clamped_angles);
      c[face_edges[3 * size_t{f} + (k + 1) % 3]] += corner.cot;
    }
  }
  return c;
}

// Mixed Voronoi areas (Meyer et al. 2003, Fig. 4), clamped below.
std::vector<double> MixedAreas(const MeshTopology& topology, const Eigen::MatrixXd& x,
                               OperatorStats* stats) {
  const uint32_t V = topology.num_vertices();
  std::vector<double> area(V, 0.0);
  const auto& faces = topology.faces();
  double total_area = 0.0;
  for (uint32_t f = 0; f < topology.num_faces(); ++f) {
    const uint32_t* v = &faces[3 * size_t{f}];
    const Eigen::Vector3d p[3] = {x.row(v[0]), x.row(v[1]), x.row(v[2])};
    const double face_area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    total_area += face_area;
    uint64_t ignored = 0;
    Corner corner[3];
    for (int k = 0; k < 3; ++k)
      corner[k] = CornerAt(p[k], p[(k + 1) % 3], p[(k + 2) % 3], &ignored);
    const bool obtuse = corner[0].obtuse || corner[1].obtuse || corner[2].obtuse;
    for (int k = 0; k < 3; ++k) {
      if (!obtuse) {
        // Voronoi region of corner k: (|pk - pk+2|^2 cot(k+1) + |pk - pk+1|^2 cot(k+2)) / 8.
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        area[v[k]] += ((p[k] - p[k2]).squaredNorm() * corner[k1].cot +
                       (p[k] - p[k1]).squaredNorm() * corner[k2].cot) /
                      8.0;
      } else {
        area[v[k]] += corner[k].obtuse ? face_area / 2.0 : face_area / 4.0;
      }
    }
  }
  double scale = topology.num_faces() > 0 ? total_area / topology.num_faces() : 0.0;
  if (!(scale > 0.0)) {
    double length = 0.0;
    for (const auto& [i, j] : topology.edges()) length += (x.row(i) - x.row(j)).norm();
    length = topology.num_edges() > 0 ? length / topology.num_edges() : 0.0;
    scale = length > 0.0 ? length * length : 1.0;
  }
  const double min_area = kMinRelativeArea * scale;
  for (uint32_t v = 0; v < V; ++v) {
    if (topology.degree(v) > 0 && !(area[v] >= min_area)) {
      area[v] = min_area;
      ++stats->clamped_areas;
    }
  }
  return area;
}

// Divides each row's slot weights by their sum; rows whose sum is not safely positive fall
// back to 1 / deg.
void NormalizeRows(const MeshTopology& topology, std::vector<double>* w, OperatorStats* stats) {
  const auto& off = topology.ring_offsets();
  for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
    double sum = 0.0, abs_sum = 0.0;
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) {
      sum += (*w)[s];
      abs_sum += std::abs((*w)[s]);
    }
    if (off[v] == off[v + 1]) continue;
    if (sum > 1e-10 * abs_sum && std::isfinite(sum)) {
      for (uint32_t s = off[v]; s < off[v + 1]; ++s) (*w)[s] /= sum;
    } else {
      const double tutte = 1.0 / topology.degree(v);
      for (uint32_t s = off[v]; s < off[v + 1]; ++s) (*w)[s] = tutte;
      ++stats->fallback_rows;
    }
  }
}

SpMat AssembleSlots(const MeshTopology& topology, const std::vector<double>& w) {
  const uint32_t V = topology.num_vertices();
  const auto& off = topology.ring_offsets();
  const auto& nbr = topology.ring_neighbors();
  std::vector<Triplet> triplets;
  triplets.reserve(w.size() + V);
  for (uint32_t v = 0; v < V; ++v) {
    double diagonal = 0.0;
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) {
      triplets.emplace_back(v, nbr[s], w[s]);
      diagonal -= w[s];
    }
    triplets.emplace_back(v, v, diagonal);
  }
  SpMat L(V, V);
  L.setFromTriplets(triplets.begin(), triplets.end());
  return L;
}

std::vector<double> EdgeToSlots(const MeshTopology& topology, const std::vector<double>& edge_w) {
  std::vector<double> w(topology.ring_neighbors().size());
  for (uint32_t e = 0; e < topology.num_edges(); ++e) {
    w[topology.edge_slots(e)[0]] = edge_w[e];
    w[topology.edge_slots(e)[1]] = edge_w[e];
  }
  return w;
}

}  // namespace

bool HasUnitSums(LaplacianKind kind) {
  return kind == LaplacianKind::kTutte || kind == LaplacianKind::kCotan ||
         kind == LaplacianKind::kMeanValue || kind == LaplacianKind::kDd ||
         kind == LaplacianKind::kDdAsymmetric || kind == LaplacianKind::kMeanValueAverage ||
         kind == LaplacianKind::kCotanAverage;
}

Result<SpMat> BuildCombinatorialLaplacian(LaplacianKind kind, const MeshTopology& topology) {
  std::vector<double> w(topology.ring_neighbors().size());
  if (kind == LaplacianKind::kKirchhoff) {
    std::fill(w.begin(), w.end(), 1.0);
  } else if (kind == LaplacianKind::kTutte) {
    const auto& off = topology.ring_offsets();
    for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
      for (uint32_t s = off[v]; s < off[v + 1]; ++s) w[s] = 1.0 / topology.degree(v);
    }
  } else {
    return InvalidArgument(std::string(LaplacianKindName(kind)) +
                           " is not a combinatorial Laplacian");
  }
  return AssembleSlots(topology, w);
}

Result<SpMat> BuildLaplacian(LaplacianKind kind, const MeshTopology& topology,
                             const Eigen::MatrixXd& positions, OperatorStats* stats) {
  OperatorStats local_stats;
  if (stats == nullptr) stats = &local_stats;
  *stats = OperatorStats();
  if (kind == LaplacianKind::kDd || kind == LaplacianKind::kDdAsymmetric) {
    return InvalidArgument("Data Dependent Laplacians come from FitSymmetricDd / FitAsymmetricDd");
  }
  if (kind == LaplacianKind::kMeanValueAverage || kind == LaplacianKind::kCotanAverage) {
    return InvalidArgument(std::string(LaplacianKindName(kind)) +
                           " is a stream kind: build mean-value or cotan on the average frame");
  }
  if (kind != LaplacianKind::kKirchhoff && kind != LaplacianKind::kTutte &&
      kind != LaplacianKind::kCotan && kind != LaplacianKind::kCotanArea &&
      kind != LaplacianKind::kSymCotan && kind != LaplacianKind::kMeanValue) {
    return InvalidArgument("unknown Laplacian kind " + std::to_string(static_cast<int>(kind)));
  }
  DDC_RETURN_IF_ERROR(CheckPositions(topology, positions));
  if (kind == LaplacianKind::kKirchhoff || kind == LaplacianKind::kTutte) {
    return BuildCombinatorialLaplacian(kind, topology);
  }
  const Eigen::MatrixXd& x = positions;
  const auto& off = topology.ring_offsets();
  const auto& ring_edges = topology.ring_edges();

  if (kind == LaplacianKind::kSymCotan || kind == LaplacianKind::kCotan ||
      kind == LaplacianKind::kCotanArea) {
    const std::vector<double> c = CotangentSums(topology, x, stats);
    if (kind == LaplacianKind::kSymCotan) {
      std::vector<double> half(c.size());
      for (size_t e = 0; e < c.size(); ++e) half[e] = 0.5 * c[e];
      return AssembleSlots(topology, EdgeToSlots(topology, half));
    }
    std::vector<double> w(ring_edges.size());
    for (size_t s = 0; s < w.size(); ++s) w[s] = c[ring_edges[s]];
    if (kind == LaplacianKind::kCotan) {
      NormalizeRows(topology, &w, stats);
    } else {
      const std::vector<double> area = MixedAreas(topology, x, stats);
      for (uint32_t v = 0; v < topology.num_vertices(); ++v) {
        for (uint32_t s = off[v]; s < off[v + 1]; ++s) w[s] /= 2.0 * area[v];
      }
    }
    return AssembleSlots(topology, w);
  }

  // Mean value (Floater 2003): per face corner at x_i, tan(angle / 2) goes to both sides of
  // the corner; then divide by the side length and normalize each row.
  std::vector<double> w(ring_edges.size(), 0.0);
  const auto& faces = topology.faces();
  const auto& face_edges = topology.face_edges();
  for (uint32_t f = 0; f < topology.num_faces(); ++f) {
    const uint32_t* v = &faces[3 * size_t{f}];
    for (int k = 0; k < 3; ++k) {
      const Corner corner = CornerAt(x.row(v[k]), x.row(v[(k + 1) % 3]), x.row(v[(k + 2) % 3]),
                                     &stats->clamped_angles);
      // Sides at corner k: (k, k+1) is face side k; (k+2, k) is face side k+2.
      w[DirectedSlot(topology, face_edges[3 * size_t{f} + k], v[k])] += corner.tan_half;
      w[DirectedSlot(topology, face_edges[3 * size_t{f} + (k + 2) % 3], v[k])] += corner.tan_half;
    }
  }
  double mean_length = 0.0;
  std::vector<double> length(topology.num_edges());
  for (uint32_t e = 0; e < topology.num_edges(); ++e) {
    length[e] = (x.row(topology.edge(e)[0]) - x.row(topology.edge(e)[1])).norm();
    mean_length += length[e];
  }
  mean_length = topology.num_edges() > 0 ? mean_length / topology.num_edges() : 0.0;
  const double min_length = kMinRelativeLength * (mean_length > 0.0 ? mean_length : 1.0);
  for (uint32_t e = 0; e < topology.num_edges(); ++e) {
    if (!(length[e] >= min_length)) {
      length[e] = min_length;
      ++stats->clamped_lengths;
    }
  }
  for (size_t s = 0; s < w.size(); ++s) w[s] /= length[ring_edges[s]];
  NormalizeRows(topology, &w, stats);
  return AssembleSlots(topology, w);
}

Result<SpMat> AssembleSymmetric(const MeshTopology& topology,
                                const std::vector<double>& edge_weights) {
  if (edge_weights.size() != topology.num_edges()) {
    return InvalidArgument(std::to_string(edge_weights.size()) + " edge weights for " +
                           std::to_string(topology.num_edges()) + " edges");
  }
  for (double w : edge_weights) {
    if (!std::isfinite(w)) return InvalidArgument("non-finite edge weight");
  }
  return AssembleSlots(topology, EdgeToSlots(topology, edge_weights));
}

Result<SpMat> AssembleAsymmetric(const MeshTopology& topology,
                                 const std::vector<double>& slot_weights) {
  if (slot_weights.size() != topology.ring_neighbors().size()) {
    return InvalidArgument(std::to_string(slot_weights.size()) + " slot weights for " +
                           std::to_string(topology.ring_neighbors().size()) + " ring slots");
  }
  for (double w : slot_weights) {
    if (!std::isfinite(w)) return InvalidArgument("non-finite slot weight");
  }
  return AssembleSlots(topology, slot_weights);
}

Result<std::vector<double>> SlotWeights(const MeshTopology& topology, const SpMat& L) {
  const uint32_t V = topology.num_vertices();
  if (L.rows() != static_cast<Eigen::Index>(V) || L.cols() != static_cast<Eigen::Index>(V)) {
    return InvalidArgument("operator is not V x V");
  }
  std::vector<double> w(topology.ring_neighbors().size(), 0.0);
  const auto& off = topology.ring_offsets();
  const auto& nbr = topology.ring_neighbors();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = L;
  for (uint32_t v = 0; v < V; ++v) {
    for (uint32_t s = off[v]; s < off[v + 1]; ++s) w[s] = rows.coeff(v, nbr[s]);
  }
  return w;
}

Result<SpMat> NormalMatrix(const SpMat& L, const std::vector<uint32_t>& anchors,
                           double anchor_weight) {
  if (L.rows() != L.cols()) return InvalidArgument("operator is not square");
  if (!(anchor_weight > 0.0) || !std::isfinite(anchor_weight)) {
    return InvalidArgument("anchor weight must be finite and positive");
  }
  const Eigen::Index V = L.rows();
  SpMat anchor_part(V, V);
  std::vector<Triplet> triplets;
  triplets.reserve(anchors.size());
  for (uint32_t a : anchors) {
    if (static_cast<Eigen::Index>(a) >= V) {
      return InvalidArgument("anchor " + std::to_string(a) + " out of range");
    }
    triplets.emplace_back(a, a, anchor_weight * anchor_weight);
  }
  anchor_part.setFromTriplets(triplets.begin(), triplets.end());
  SpMat N = SpMat(L.transpose()) * L;
  N += anchor_part;
  N.makeCompressed();
  return N;
}

}  // namespace ddc::laplacian
