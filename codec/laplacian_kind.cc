// SPDX-License-Identifier: Apache-2.0
#include "ddcodec/laplacian_kind.h"

#include <array>
#include <string>
#include <utility>

namespace ddc {
namespace {

constexpr std::array<std::pair<LaplacianKind, const char*>, 6> kKindNames = {{
    {LaplacianKind::kDd, "dd"},
    {LaplacianKind::kDdAsymmetric, "dd-asym"},
    {LaplacianKind::kMeanValueAverage, "mv-average"},
    {LaplacianKind::kCotanAverage, "cotan-average"},
    {LaplacianKind::kTutte, "tutte"},
    {LaplacianKind::kKirchhoff, "kirchhoff"},
}};

}  // namespace

const char* LaplacianKindName(LaplacianKind kind) {
  for (const auto& [k, name] : kKindNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

Result<LaplacianKind> ParseLaplacianKind(const std::string& name) {
  std::string valid;
  for (const auto& [k, n] : kKindNames) {
    if (name == n) return k;
    valid += valid.empty() ? n : std::string(", ") + n;
  }
  return Status(StatusCode::kInvalidArgument,
                "unknown Laplacian kind '" + name + "' (valid: " + valid + ")");
}

}  // namespace ddc
