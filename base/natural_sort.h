// SPDX-License-Identifier: Apache-2.0
// Natural ordering of file names: digit runs compare by numeric value ("2" < "10"),
// everything else bytewise. Used to order the frames of a folder.
#ifndef DDC_BASE_NATURAL_SORT_H_
#define DDC_BASE_NATURAL_SORT_H_

#include <string_view>

namespace ddc::base {

// Three-way natural comparison: < 0 when a sorts before b, 0 only when a == b.
// Digit runs are compared by value (leading zeros ignored; no length limit, no overflow);
// other bytes compare as unsigned char. Names equal in that sense ("01" vs "1",
// "a01b2" vs "a1b02") fall back to plain bytewise order, so the order is total and strict.
int NaturalCompare(std::string_view a, std::string_view b);

}  // namespace ddc::base

#endif  // DDC_BASE_NATURAL_SORT_H_
