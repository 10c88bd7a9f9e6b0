// SPDX-License-Identifier: Apache-2.0
// Bounds-checked little-endian byte I/O: ByteWriter appends fixed-width fields and LEB128
// varints to a growable buffer; ByteReader reads them back from a caller-owned span and never
// reads past its end. Both are the vocabulary of every byte the codec puts on the wire
// (docs/FORMAT.md, "Byte-level conventions").
#ifndef DDC_BITSTREAM_BYTE_IO_H_
#define DDC_BITSTREAM_BYTE_IO_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ddcodec/status.h"

namespace ddc::bitstream {

// A non-owning view of bytes: data[0..size). data may be null only when size == 0.
struct ByteSpan {
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// Longest LEB128 encoding of a uint64_t.
inline constexpr size_t kMaxVarintBytes = 10;

// Appends to an owned std::vector<uint8_t>. Multi-byte fields are little-endian. Varints are
// unsigned LEB128 (7 bits per byte, least significant group first, bit 7 = "more follows"),
// always in their shortest form; signed varints are zigzag-mapped first
// (0, -1, 1, -2, ... -> 0, 1, 2, 3, ...). Not thread-safe; no method fails (allocation
// failure throws std::bad_alloc like any std::vector).
class ByteWriter {
 public:
  ByteWriter() = default;

  void WriteU8(uint8_t v) { buffer_.push_back(v); }
  void WriteU16(uint16_t v);
  void WriteU32(uint32_t v);
  void WriteU64(uint64_t v);
  void WriteVarint(uint64_t v);
  void WriteSignedVarint(int64_t v);
  // Appends n bytes from data (data may be null when n == 0).
  void WriteBytes(const uint8_t* data, size_t n);
  // Appends varint(n) followed by the n bytes: a length-prefixed blob (ByteReader::ReadBlob).
  void WriteBlob(const uint8_t* data, size_t n);
  void WriteBlob(const std::vector<uint8_t>& bytes) { WriteBlob(bytes.data(), bytes.size()); }

  void Reserve(size_t n) { buffer_.reserve(n); }
  const uint8_t* data() const { return buffer_.data(); }
  size_t size() const { return buffer_.size(); }
  // Read access for patching already written bytes (e.g. a checksum). Index < size().
  uint8_t* mutable_data() { return buffer_.data(); }
  const std::vector<uint8_t>& bytes() const { return buffer_; }
  // Moves the buffer out; the writer is empty afterwards and may be reused.
  std::vector<uint8_t> Take();

 private:
  std::vector<uint8_t> buffer_;
};

// Reads from a caller-owned span that must outlive the reader. Every read either succeeds and
// advances, or fails and leaves the position unchanged:
//   kTruncated   fewer bytes remain than the field needs (more input could help);
//   kCorruptData a varint longer than 10 bytes, overflowing 64 bits, or not in shortest form.
// Safe on untrusted input: never reads outside [data, data + size). Not thread-safe.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : begin_(data), pos_(data), end_(data + size) {}
  explicit ByteReader(ByteSpan span) : ByteReader(span.data, span.size) {}

  Result<uint8_t> ReadU8();
  Result<uint16_t> ReadU16();
  Result<uint32_t> ReadU32();
  Result<uint64_t> ReadU64();
  Result<uint64_t> ReadVarint();
  Result<int64_t> ReadSignedVarint();
  // A view of the next n bytes (into the caller's buffer, no copy).
  Result<ByteSpan> ReadBytes(size_t n);
  // varint length n, then n bytes (ByteWriter::WriteBlob). The length is checked against
  // remaining() before anything else, so a huge length is kTruncated, never an allocation.
  Result<ByteSpan> ReadBlob();
  Status Skip(size_t n);

  size_t remaining() const { return static_cast<size_t>(end_ - pos_); }
  size_t position() const { return static_cast<size_t>(pos_ - begin_); }
  size_t size() const { return static_cast<size_t>(end_ - begin_); }
  bool AtEnd() const { return pos_ == end_; }
  // The next unread byte (== end when AtEnd()).
  const uint8_t* current() const { return pos_; }

 private:
  Status NeedBytes(size_t n, const char* what) const;

  const uint8_t* begin_;
  const uint8_t* pos_;
  const uint8_t* end_;
};

// Zigzag mapping used by the signed varints.
inline uint64_t ZigzagEncode(int64_t v) {
  return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63);
}
inline int64_t ZigzagDecode(uint64_t u) { return static_cast<int64_t>((u >> 1) ^ (~(u & 1) + 1)); }

// Little-endian loads/stores on raw memory (no alignment requirement).
inline uint16_t LoadLe16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline uint32_t LoadLe32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
inline uint64_t LoadLe64(const uint8_t* p) {
  return static_cast<uint64_t>(LoadLe32(p)) | (static_cast<uint64_t>(LoadLe32(p + 4)) << 32);
}
inline void StoreLe32(uint32_t v, uint8_t* p) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
inline void StoreLe64(uint64_t v, uint8_t* p) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}

}  // namespace ddc::bitstream

#endif  // DDC_BITSTREAM_BYTE_IO_H_
