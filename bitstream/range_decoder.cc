// SPDX-License-Identifier: Apache-2.0
#include "bitstream/range_decoder.h"

#include <string>

namespace ddc::bitstream {

RangeDecoder::RangeDecoder(const uint8_t* data, size_t size)
    : begin_(data), pos_(data), end_(data + size) {
  Init();
}

RangeDecoder::RangeDecoder(ByteReader* in)
    : begin_(in->current()),
      pos_(in->current()),
      end_(in->current() + in->remaining()),
      reader_(in) {
  Init();
}

void RangeDecoder::Init() {
  for (size_t i = 0; i < kRangeCoderMinBytes; ++i) code_ = (code_ << 8) | NextByte();
}

Status RangeDecoder::status() const {
  if (overread_) {
    return Status(reader_ != nullptr ? StatusCode::kTruncated : StatusCode::kCorruptData,
                  "range decoder ran " + std::to_string(overread_bytes_) +
                      " bytes past the end of its " + std::to_string(end_ - begin_) +
                      "-byte input");
  }
  if (corrupt_) {
    return Status(StatusCode::kCorruptData, "range decoder produced an impossible symbol");
  }
  return OkStatus();
}

Status RangeDecoder::Finish() {
  if (reader_ != nullptr && !finished_) {
    const size_t consumed = static_cast<size_t>(pos_ - begin_);
    // consumed <= reader_->remaining() by construction.
    (void)reader_->Skip(consumed);
  }
  finished_ = true;
  Status s = status();
  if (!s.ok()) return s;
  // A valid stream ends with code == 0: the encoder's flush writes the low end of the final
  // interval, and the decoder tracks code = value - low.
  if (code_ != 0) {
    return Status(StatusCode::kCorruptData, "range-coded data does not end where expected");
  }
  if (reader_ == nullptr && pos_ != end_) {
    return Status(StatusCode::kCorruptData,
                  std::to_string(end_ - pos_) + " unused bytes after range-coded data");
  }
  return OkStatus();
}

}  // namespace ddc::bitstream
