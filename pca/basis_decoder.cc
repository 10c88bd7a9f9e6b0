// SPDX-License-Identifier: Apache-2.0
#include "pca/basis_decoder.h"

#include <new>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "base/status_macros.h"
#include "bitstream/range_decoder.h"

namespace ddc::pca {
namespace {

// Decodes one vector (order symbol, then 3F residuals) into values.
Status DecodeVector(uint32_t num_frames, int32_t max_magnitude, internal::BasisContexts* contexts,
                    bitstream::RangeDecoder* dec, std::vector<int32_t>* residuals,
                    int32_t* values) {
  const uint32_t symbol = contexts->orders().Decode(*dec);  // < kNumTemporalPredictions
  for (int32_t& e : *residuals) {
    e = contexts->ResidualModel().Decode(*dec);
    contexts->Push(e);
  }
  // A truncated stream decodes zeros: report the truncation rather than what follows from it.
  DDC_RETURN_IF_ERROR(dec->status());
  return UndoPrediction(residuals->data(), num_frames, static_cast<TemporalPrediction>(symbol),
                        max_magnitude, values);
}

Result<QuantizedBasis> DecodeBasisImpl(bitstream::ByteReader* in, const BasisLayout& layout) {
  DDC_RETURN_IF_ERROR(ValidateBasisLayout(layout));
  const uint32_t num_frames = layout.num_frames;
  const size_t width = 3 * size_t{num_frames};
  QuantizedBasis q;
  q.layout = layout;
  q.mean.resize(width);
  // The basis grows one vector at a time as it decodes, so a header declaring a huge F x r
  // with a tiny payload fails at its first overrun instead of allocating 3F x r values first.
  std::vector<int32_t> residuals(width);
  {
    internal::BasisContexts contexts;
    bitstream::RangeDecoder dec(in);
    const Status s =
        DecodeVector(num_frames, kMaxMeanMagnitude, &contexts, &dec, &residuals, q.mean.data());
    const Status finish = dec.Finish();
    DDC_RETURN_IF_ERROR(finish);  // a truncation is reported as such, before a bad value
    DDC_RETURN_IF_ERROR(s);
  }
  {
    internal::BasisContexts contexts;
    bitstream::RangeDecoder dec(in);
    const int32_t scale = BasisScale(layout.basis_bits);
    Status s;
    for (uint32_t j = 0; j < layout.rank && s.ok(); ++j) {
      q.basis.resize(size_t{j + 1} * width);
      s = DecodeVector(num_frames, scale, &contexts, &dec, &residuals,
                       q.basis.data() + size_t{j} * width);
    }
    const Status finish = dec.Finish();
    DDC_RETURN_IF_ERROR(finish);
    DDC_RETURN_IF_ERROR(s);
  }
  return q;
}

}  // namespace

Result<QuantizedBasis> DecodeBasis(bitstream::ByteReader* in, const BasisLayout& layout) {
  try {
    return DecodeBasisImpl(in, layout);
  } catch (const std::bad_alloc&) {
    return OutOfMemory("cannot allocate the decoded basis");
  }
}

}  // namespace ddc::pca
