// SPDX-License-Identifier: Apache-2.0
#include "codec/integer_columns_decoder.h"

#include <array>
#include <cstdlib>
#include <vector>

#include "base/status_macros.h"
#include "bitstream/adaptive_models.h"
#include "bitstream/range_decoder.h"

namespace ddc::codec {

Result<Eigen::MatrixXi> DecodeIntegerColumns(bitstream::ByteReader* in, Eigen::Index rows,
                                             Eigen::Index cols, ColumnContexts contexts) {
  // Column-major values, grown one column at a time: a header declaring a huge rows x cols
  // with a tiny payload fails at the first column that overruns it, having allocated only
  // what was decoded (the adaptive models may code a column in very few bytes, so the
  // payload size alone does not bound rows x cols).
  std::vector<int32_t> values;
  const size_t height = static_cast<size_t>(rows);
  bitstream::RangeDecoder decoder(in);
  for (Eigen::Index c = 0; c < cols; ++c) {
    values.resize(height * static_cast<size_t>(c + 1));
    int32_t* column = values.data() + height * static_cast<size_t>(c);
    const int32_t* previous = c == 0 ? nullptr : column - height;
    std::array<bitstream::AdaptiveIntegerModel, kColumnContexts> models;
    for (size_t r = 0; r < height; ++r) {
      const int context = (previous == nullptr || contexts == ColumnContexts::kNone)
                              ? 0
                              : ColumnContext(previous[r]);
      const int32_t v = models[context].Decode(decoder);
      DDC_FAIL_IF(v > kMaxQuantizedMagnitude || v < -kMaxQuantizedMagnitude, kCorruptData,
                  "quantized value out of range");
      column[r] = v;
    }
    DDC_RETURN_IF_ERROR(decoder.status());
  }
  DDC_RETURN_IF_ERROR(decoder.Finish());
  return Eigen::MatrixXi(Eigen::Map<const Eigen::MatrixXi>(values.data(), rows, cols));
}

}  // namespace ddc::codec
