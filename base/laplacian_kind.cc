// SPDX-License-Identifier: Apache-2.0
// The one name table of ddcodec/laplacian_kind.h. In base/ so that every layer that names a
// kind (laplacian, processing, codec) reaches it.
#include "ddcodec/laplacian_kind.h"

#include <string>

namespace ddc {
namespace {

struct KindName {
  LaplacianKind kind;
  const char* name;
};

// Primary names first (LaplacianKindName returns the first match), then the older aliases.
constexpr KindName kKindNames[] = {
    {LaplacianKind::kDd, "dd"},
    {LaplacianKind::kDdAsymmetric, "dd-asym"},
    {LaplacianKind::kMeanValueAverage, "mv-average"},
    {LaplacianKind::kCotanAverage, "cotan-average"},
    {LaplacianKind::kTutte, "tutte"},
    {LaplacianKind::kKirchhoff, "kirchhoff"},
    {LaplacianKind::kCotan, "cotan"},
    {LaplacianKind::kCotanArea, "cotan-area"},
    {LaplacianKind::kSymCotan, "sym-cotan"},
    {LaplacianKind::kMeanValue, "mean-value"},
    {LaplacianKind::kDd, "dd-symmetric"},
    {LaplacianKind::kDdAsymmetric, "dd-asymmetric"},
};

bool AnyKind(LaplacianKind) { return true; }

}  // namespace

const char* LaplacianKindName(LaplacianKind kind) {
  for (const KindName& entry : kKindNames) {
    if (entry.kind == kind) return entry.name;
  }
  return "unknown";
}

Result<LaplacianKind> ParseLaplacianKind(const std::string& name) {
  return ParseLaplacianKind(name, AnyKind);
}

Result<LaplacianKind> ParseLaplacianKind(const std::string& name, bool (*accepts)(LaplacianKind)) {
  for (const KindName& entry : kKindNames) {
    if (name != entry.name) continue;
    if (accepts(entry.kind)) return entry.kind;
    return Status(StatusCode::kInvalidArgument,
                  "Laplacian kind '" + name +
                      "' cannot be used here (valid: " + LaplacianKindNames(accepts) + ")");
  }
  return Status(StatusCode::kInvalidArgument, "unknown Laplacian kind '" + name +
                                                  "' (valid: " + LaplacianKindNames(accepts) + ")");
}

std::string LaplacianKindNames(bool (*accepts)(LaplacianKind)) {
  std::string names;
  for (LaplacianKind kind : kAllLaplacianKinds) {
    if (!accepts(kind)) continue;
    if (!names.empty()) names += ", ";
    names += LaplacianKindName(kind);
  }
  return names;
}

bool IsKnownLaplacian(LaplacianKind kind) {
  for (LaplacianKind known : kAllLaplacianKinds) {
    if (known == kind) return true;
  }
  return false;
}

bool IsStreamLaplacian(LaplacianKind kind) {
  return static_cast<uint8_t>(kind) <= static_cast<uint8_t>(LaplacianKind::kKirchhoff);
}

bool IsSymmetricLaplacian(LaplacianKind kind) {
  return kind == LaplacianKind::kKirchhoff || kind == LaplacianKind::kSymCotan ||
         kind == LaplacianKind::kDd;
}

}  // namespace ddc
