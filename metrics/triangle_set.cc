// SPDX-License-Identifier: Apache-2.0
// ddc::FindUnmatchedTriangle(): two triangle lists compared as multisets of oriented
// triangles, by sorting each triangle rotated to start at its smallest corner.
#include <algorithm>
#include <array>
#include <vector>

#include "ddcodec/metrics.h"

namespace ddc {
namespace {

// The triangle's corners rotated to start at its smallest one (orientation kept), then its
// index in the list.
using Keyed = std::array<uint64_t, 4>;

std::vector<Keyed> SortedByCorners(const uint32_t* triangles, size_t num_triangles) {
  std::vector<Keyed> keyed(num_triangles);
  for (size_t t = 0; t < num_triangles; ++t) {
    const uint32_t* c = triangles + 3 * t;
    const int first = c[1] < c[0] && c[1] <= c[2] ? 1 : c[2] < c[0] && c[2] < c[1] ? 2 : 0;
    keyed[t] = {c[first], c[(first + 1) % 3], c[(first + 2) % 3], t};
  }
  std::sort(keyed.begin(), keyed.end());
  return keyed;
}

bool SameCorners(const Keyed& a, const Keyed& b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

TriangleMismatch Unmatched(bool in_first, const uint32_t* triangles, uint64_t index) {
  TriangleMismatch m;
  m.found = true;
  m.in_first = in_first;
  m.index = static_cast<size_t>(index);
  for (int k = 0; k < 3; ++k) m.corners[k] = triangles[3 * m.index + k];
  return m;
}

}  // namespace

TriangleMismatch FindUnmatchedTriangle(const uint32_t* first, size_t num_first,
                                       const uint32_t* second, size_t num_second) {
  if (num_first == num_second && std::equal(first, first + 3 * num_first, second)) return {};
  const std::vector<Keyed> a = SortedByCorners(first, num_first);
  const std::vector<Keyed> b = SortedByCorners(second, num_second);
  // Merge: the smallest unmatched triangle of either list; within equal triangles, the
  // copies beyond the other list's count are unmatched.
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (SameCorners(a[i], b[j])) {
      ++i;
      ++j;
    } else if (a[i] < b[j]) {
      return Unmatched(true, first, a[i][3]);
    } else {
      return Unmatched(false, second, b[j][3]);
    }
  }
  if (i < a.size()) return Unmatched(true, first, a[i][3]);
  if (j < b.size()) return Unmatched(false, second, b[j][3]);
  return {};
}

}  // namespace ddc
