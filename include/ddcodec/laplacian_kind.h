// SPDX-License-Identifier: Apache-2.0
// The discrete Laplacians a stream can be coded with: the format's one enum, shared by the
// encoder's options and the decoder's stream description.
#ifndef DDCODEC_LAPLACIAN_KIND_H_
#define DDCODEC_LAPLACIAN_KIND_H_

#include <cstdint>
#include <string>

#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// The discrete Laplacian the δ-trajectories are taken with. Values are written to the
// stream: append only, never renumber.
enum class LaplacianKind : uint8_t {
  // Data Dependent Laplacian (Dvořák 2018, §5): symmetric edge weights with unit row sums,
  // least-squares fitted so that L·C ≈ 0 on the PCA coefficients; weights are transmitted.
  kDd = 0,
  // Asymmetric DD (thesis §6.3.4): independent per-vertex fits; twice the weights to send.
  kDdAsymmetric = 1,
  // Mean-value weights (Floater) on the decoded per-vertex temporal average frame: the
  // Váša et al. 2014 baseline. The average frame is transmitted.
  kMeanValueAverage = 2,
  // Cotangent weights with unit row sums on the decoded average frame.
  kCotanAverage = 3,
  // Tutte (1/deg) and Kirchhoff (1): connectivity only, nothing extra to send.
  kTutte = 4,
  kKirchhoff = 5,
};

// "dd", "dd-asym", "mv-average", "cotan-average", "tutte", "kirchhoff".
DDC_EXPORT const char* LaplacianKindName(LaplacianKind kind);
// Inverse of LaplacianKindName; kInvalidArgument listing the valid names otherwise.
DDC_EXPORT Result<LaplacianKind> ParseLaplacianKind(const std::string& name);

}  // namespace ddc

#endif  // DDCODEC_LAPLACIAN_KIND_H_
