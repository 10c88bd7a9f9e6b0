// SPDX-License-Identifier: Apache-2.0
// Morphing by interpolating differential coordinates (thesis §3.5; Alexa 2003), whole-mesh
// or partial (per-vertex t), linear or with Rodrigues rotation and length interpolation.
// See ddcodec/processing.h.
#include <algorithm>
#include <cmath>

#include "base/status_macros.h"
#include "ddcodec/processing.h"
#include "processing/constraints.h"
#include "processing/linear_solve.h"
#include "processing/operator.h"

namespace ddc {
namespace {

using processing::SpMat;

// delta0 turned toward delta1 by t times the angle between them, about their common
// normal, with its length interpolated linearly (Rodrigues' rotation formula).
Eigen::RowVector3d RotateDelta(const Eigen::RowVector3d& d0, const Eigen::RowVector3d& d1,
                               double t) {
  const double n0 = d0.norm(), n1 = d1.norm();
  const double tiny = 1e-12 * std::max(n0, n1);
  if (!(n0 > tiny) || !(n1 > tiny)) return (1.0 - t) * d0 + t * d1;
  const Eigen::Vector3d a = d0.transpose() / n0, b = d1.transpose() / n1;
  Eigen::Vector3d axis = a.cross(b);
  const double sin_angle = axis.norm();
  const double angle = std::atan2(sin_angle, a.dot(b));
  if (sin_angle < 1e-12) {
    if (a.dot(b) > 0.0) return ((1.0 - t) * n0 + t * n1) * a.transpose();  // parallel
    // Antiparallel: any axis perpendicular to a.
    axis = a.cross(std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  }
  axis.normalize();
  const double phi = t * angle;
  const Eigen::Vector3d rotated = a * std::cos(phi) + axis.cross(a) * std::sin(phi) +
                                  axis * axis.dot(a) * (1.0 - std::cos(phi));
  return ((1.0 - t) * n0 + t * n1) * rotated.transpose();
}

}  // namespace

Result<TriangleMesh> Morph(const TriangleMesh& source, const TriangleMesh& target, double t,
                           const MorphOptions& options) {
  return processing::GuardAlloc("Morph", [&]() -> Result<TriangleMesh> {
    DDC_ASSIGN_OR_RETURN(const laplacian::MeshTopology topology, processing::TopologyOf(source));
    DDC_RETURN_IF_ERROR(ValidateMesh(target));
    DDC_FAIL_IF(source.num_vertices != target.num_vertices, kInvalidArgument,
                "source and target vertex counts differ (" + std::to_string(source.num_vertices) +
                    " vs " + std::to_string(target.num_vertices) + ")");
    DDC_FAIL_IF(source.triangles != target.triangles, kInvalidArgument,
                "source and target triangle lists differ");
    const uint32_t n = source.num_vertices;
    std::vector<double> ti;
    if (options.vertex_t.empty()) {
      DDC_FAIL_IF(!(t >= 0.0 && t <= 1.0), kInvalidArgument, "morph t must be in [0, 1]");
      ti.assign(n, t);
    } else {
      DDC_FAIL_IF(options.vertex_t.size() != n, kInvalidArgument,
                  "vertex_t must hold one value per vertex");
      for (double v : options.vertex_t) {
        DDC_FAIL_IF(!(v >= 0.0 && v <= 1.0), kInvalidArgument, "every vertex_t must be in [0, 1]");
      }
      ti = options.vertex_t;
    }
    DDC_FAIL_IF(!(options.anchor_weight > 0.0) || !std::isfinite(options.anchor_weight),
                kInvalidArgument, "anchor_weight must be finite and > 0");
    const int interpolation = static_cast<int>(options.interpolation);
    DDC_FAIL_IF(interpolation < 0 || interpolation > 1, kInvalidArgument,
                "unknown delta interpolation");

    std::vector<uint32_t> anchors = options.anchors;
    if (anchors.empty()) {
      DDC_ASSIGN_OR_RETURN(anchors,
                           FarthestPointSamples(source, std::max(1u, options.num_anchors)));
    }
    std::vector<uint8_t> owner(n, 0);
    DDC_RETURN_IF_ERROR(processing::MarkSet(anchors, "anchor", 1, &owner));
    DDC_RETURN_IF_ERROR(processing::EveryComponentConstrained(topology, owner, "anchor"));

    const Eigen::MatrixXd x0 = processing::ToMatrix(source.positions, n);
    const Eigen::MatrixXd x1 = processing::ToMatrix(target.positions, n);
    SpMat L0, L1;
    double scale = 1.0;
    if (options.laplacian.kind == LaplacianKind::kDd ||
        options.laplacian.kind == LaplacianKind::kDdAsymmetric) {
      Eigen::MatrixXd both(n, 6);
      both << x0, x1;
      DDC_ASSIGN_OR_RETURN(const processing::Operator op,
                           processing::BuildOperator(options.laplacian, topology, x0, &both));
      L0 = op.L;
      L1 = op.L;
      scale = op.scale;
    } else {
      DDC_ASSIGN_OR_RETURN(const processing::Operator op0,
                           processing::BuildOperator(options.laplacian, topology, x0));
      DDC_ASSIGN_OR_RETURN(const processing::Operator op1,
                           processing::BuildOperator(options.laplacian, topology, x1));
      L0 = op0.L;
      L1 = op1.L;
      scale = 0.5 * (op0.scale + op1.scale);
    }
    const Eigen::MatrixXd d0 = L0 * x0, d1 = L1 * x1;
    // L_t = diag(1 - t) L0 + diag(t) L1, row by row.
    Eigen::VectorXd tv = Eigen::Map<const Eigen::VectorXd>(ti.data(), n);
    const SpMat Lt =
        SpMat((Eigen::VectorXd::Ones(n) - tv).asDiagonal() * L0) + SpMat(tv.asDiagonal() * L1);
    Eigen::MatrixXd delta(n, 3);
    for (uint32_t v = 0; v < n; ++v) {
      delta.row(v) = options.interpolation == DeltaInterpolation::kLinear
                         ? Eigen::RowVector3d((1.0 - ti[v]) * d0.row(v) + ti[v] * d1.row(v))
                         : RotateDelta(d0.row(v), d1.row(v), ti[v]);
    }
    processing::PositionConstraints c;
    c.soft = anchors;
    c.soft_positions.resize(static_cast<Eigen::Index>(anchors.size()), 3);
    for (size_t i = 0; i < anchors.size(); ++i) {
      const uint32_t a = anchors[i];
      c.soft_positions.row(static_cast<Eigen::Index>(i)) =
          (1.0 - ti[a]) * x0.row(a) + ti[a] * x1.row(a);
      c.soft_weights.push_back(options.anchor_weight * scale);
    }
    DDC_ASSIGN_OR_RETURN(const Eigen::MatrixXd x,
                         processing::SolveConstrainedLeastSquares(Lt, delta, c));
    TriangleMesh out = source;
    out.positions = processing::FromMatrix(x);
    return out;
  });
}

}  // namespace ddc
