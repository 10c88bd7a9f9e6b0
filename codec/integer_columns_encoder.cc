// SPDX-License-Identifier: Apache-2.0
#include "codec/integer_columns_encoder.h"

#include <array>

#include "bitstream/adaptive_models.h"
#include "bitstream/range_encoder.h"

namespace ddc::codec {

void EncodeIntegerColumns(const Eigen::MatrixXi& values, ColumnContexts contexts,
                          bitstream::ByteWriter* out) {
  bitstream::RangeEncoder encoder(out);
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    std::array<bitstream::AdaptiveIntegerModel, kColumnContexts> models;
    for (Eigen::Index r = 0; r < values.rows(); ++r) {
      const int context =
          (c == 0 || contexts == ColumnContexts::kNone) ? 0 : ColumnContext(values(r, c - 1));
      models[context].Encode(encoder, values(r, c));
    }
  }
  encoder.Finish();
}

}  // namespace ddc::codec
