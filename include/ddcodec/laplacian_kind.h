// SPDX-License-Identifier: Apache-2.0
// The discrete Laplacians of the library: one enum and one name table for the codec (the
// stream kinds), the mesh processing API (ddcodec/processing.h) and the command-line tools.
#ifndef DDCODEC_LAPLACIAN_KIND_H_
#define DDCODEC_LAPLACIAN_KIND_H_

#include <cstdint>
#include <string>

#include "ddcodec/export.h"
#include "ddcodec/status.h"

namespace ddc {

// Values 0..5 are the stream kinds: the value is written to the stream (docs/FORMAT.md), so
// append only, never renumber. The values after them are operators for mesh processing that
// no stream can be coded with.
enum class LaplacianKind : uint8_t {
  // Data Dependent Laplacian (Dvořák 2018, §5): symmetric edge weights with unit row sums,
  // least-squares fitted so that L·C ≈ 0 on the data; the codec transmits the weights.
  kDd = 0,
  // Asymmetric DD (thesis §6.3.4): independent per-vertex fits; twice the weights to send.
  kDdAsymmetric = 1,
  // kMeanValue on the decoded per-vertex temporal average frame: the Váša et al. 2014
  // baseline. The average frame is transmitted.
  kMeanValueAverage = 2,
  // kCotan on the decoded average frame.
  kCotanAverage = 3,
  // Tutte (1/deg) and Kirchhoff (1): connectivity only, nothing extra to send.
  kTutte = 4,
  kKirchhoff = 5,
  // Not stream kinds. Cotangent weights normalized to unit row sums.
  kCotan = 6,
  // (cot a + cot b) / (2 A_i), A_i Meyer's mixed area: the Laplace-Beltrami operator.
  kCotanArea = 7,
  // (cot a + cot b) / 2: the symmetric FEM stiffness matrix.
  kSymCotan = 8,
  // Floater's mean value weights, unit row sums.
  kMeanValue = 9,
};

// Every kind, in value order.
inline constexpr LaplacianKind kAllLaplacianKinds[] = {
    LaplacianKind::kDd,           LaplacianKind::kDdAsymmetric, LaplacianKind::kMeanValueAverage,
    LaplacianKind::kCotanAverage, LaplacianKind::kTutte,        LaplacianKind::kKirchhoff,
    LaplacianKind::kCotan,        LaplacianKind::kCotanArea,    LaplacianKind::kSymCotan,
    LaplacianKind::kMeanValue};

// "dd", "dd-asym", "mv-average", "cotan-average", "tutte", "kirchhoff", "cotan", "cotan-area",
// "sym-cotan", "mean-value"; "unknown" for a value outside the enum (never null).
DDC_EXPORT const char* LaplacianKindName(LaplacianKind kind);

// Inverse of LaplacianKindName; also accepts the older names "dd-symmetric" (kDd) and
// "dd-asymmetric" (kDdAsymmetric). kInvalidArgument listing the kinds' names otherwise.
DDC_EXPORT Result<LaplacianKind> ParseLaplacianKind(const std::string& name);

// ParseLaplacianKind restricted to the kinds `accepts` is true for (e.g. IsStreamLaplacian):
// kInvalidArgument for an unknown name and for a kind `accepts` rejects, the message listing
// the names it accepts.
DDC_EXPORT Result<LaplacianKind> ParseLaplacianKind(const std::string& name,
                                                    bool (*accepts)(LaplacianKind));

// The names of the kinds `accepts` is true for, in value order, separated by ", ".
DDC_EXPORT std::string LaplacianKindNames(bool (*accepts)(LaplacianKind));

// True for the values of the enum (kAllLaplacianKinds); false for a value cast from anything
// else.
DDC_EXPORT bool IsKnownLaplacian(LaplacianKind kind);

// True for the kinds a stream can be coded with (values 0..5): what the encoder accepts.
DDC_EXPORT bool IsStreamLaplacian(LaplacianKind kind);

// True for the kinds symmetric by construction: kirchhoff, sym-cotan and dd.
DDC_EXPORT bool IsSymmetricLaplacian(LaplacianKind kind);

}  // namespace ddc

#endif  // DDCODEC_LAPLACIAN_KIND_H_
