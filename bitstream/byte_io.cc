// SPDX-License-Identifier: Apache-2.0
#include "bitstream/byte_io.h"

#include <string>
#include <utility>

#include "base/status_macros.h"

namespace ddc::bitstream {

void ByteWriter::WriteU16(uint16_t v) {
  buffer_.push_back(static_cast<uint8_t>(v));
  buffer_.push_back(static_cast<uint8_t>(v >> 8));
}

void ByteWriter::WriteU32(uint32_t v) {
  uint8_t b[4];
  StoreLe32(v, b);
  buffer_.insert(buffer_.end(), b, b + 4);
}

void ByteWriter::WriteU64(uint64_t v) {
  uint8_t b[8];
  StoreLe64(v, b);
  buffer_.insert(buffer_.end(), b, b + 8);
}

void ByteWriter::WriteVarint(uint64_t v) {
  while (v >= 0x80) {
    buffer_.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  buffer_.push_back(static_cast<uint8_t>(v));
}

void ByteWriter::WriteSignedVarint(int64_t v) { WriteVarint(ZigzagEncode(v)); }

void ByteWriter::WriteBytes(const uint8_t* data, size_t n) {
  if (n == 0) return;
  buffer_.insert(buffer_.end(), data, data + n);
}

void ByteWriter::WriteBlob(const uint8_t* data, size_t n) {
  WriteVarint(n);
  WriteBytes(data, n);
}

std::vector<uint8_t> ByteWriter::Take() {
  std::vector<uint8_t> out = std::move(buffer_);
  buffer_.clear();
  return out;
}

Status ByteReader::NeedBytes(size_t n, const char* what) const {
  if (remaining() >= n) return OkStatus();
  return Status(StatusCode::kTruncated, std::string(what) + ": needs " + std::to_string(n) +
                                            " bytes at offset " + std::to_string(position()) +
                                            ", " + std::to_string(remaining()) + " left");
}

Result<uint8_t> ByteReader::ReadU8() {
  if (pos_ == end_) return NeedBytes(1, "u8");
  return *pos_++;
}

Result<uint16_t> ByteReader::ReadU16() {
  if (remaining() < 2) return NeedBytes(2, "u16");
  const uint16_t v = LoadLe16(pos_);
  pos_ += 2;
  return v;
}

Result<uint32_t> ByteReader::ReadU32() {
  if (remaining() < 4) return NeedBytes(4, "u32");
  const uint32_t v = LoadLe32(pos_);
  pos_ += 4;
  return v;
}

Result<uint64_t> ByteReader::ReadU64() {
  if (remaining() < 8) return NeedBytes(8, "u64");
  const uint64_t v = LoadLe64(pos_);
  pos_ += 8;
  return v;
}

Result<uint64_t> ByteReader::ReadVarint() {
  uint64_t v = 0;
  for (size_t i = 0; i < kMaxVarintBytes; ++i) {
    if (pos_ + i == end_) {
      return Status(StatusCode::kTruncated,
                    "varint at offset " + std::to_string(position()) + " runs past the end");
    }
    const uint8_t b = pos_[i];
    if (i == kMaxVarintBytes - 1 && b > 1) {
      return Status(StatusCode::kCorruptData,
                    "varint at offset " + std::to_string(position()) + " overflows 64 bits");
    }
    v |= static_cast<uint64_t>(b & 0x7F) << (7 * i);
    if ((b & 0x80) == 0) {
      if (b == 0 && i > 0) {
        return Status(StatusCode::kCorruptData,
                      "varint at offset " + std::to_string(position()) + " is not minimal");
      }
      pos_ += i + 1;
      return v;
    }
  }
  return Status(StatusCode::kCorruptData,
                "varint at offset " + std::to_string(position()) + " is longer than 10 bytes");
}

Result<int64_t> ByteReader::ReadSignedVarint() {
  Result<uint64_t> u = ReadVarint();
  if (!u.ok()) return u.status();
  return ZigzagDecode(u.value());
}

Result<ByteSpan> ByteReader::ReadBytes(size_t n) {
  if (remaining() < n) return NeedBytes(n, "byte block");
  ByteSpan span{pos_, n};
  pos_ += n;
  return span;
}

Result<ByteSpan> ByteReader::ReadBlob() {
  const uint8_t* const start = pos_;
  Result<uint64_t> n = ReadVarint();
  if (!n.ok()) return n.status();
  if (n.value() > remaining()) {
    Status s(StatusCode::kTruncated, "blob at offset " + std::to_string(start - begin_) +
                                         " declares " + std::to_string(n.value()) + " bytes, " +
                                         std::to_string(remaining()) + " left");
    pos_ = start;
    return s;
  }
  ByteSpan span{pos_, static_cast<size_t>(n.value())};
  pos_ += span.size;
  return span;
}

Status ByteReader::Skip(size_t n) {
  DDC_RETURN_IF_ERROR(NeedBytes(n, "skip"));
  pos_ += n;
  return OkStatus();
}

}  // namespace ddc::bitstream
