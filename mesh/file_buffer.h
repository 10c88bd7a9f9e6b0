// SPDX-License-Identifier: Apache-2.0
// Whole-file reads into one uninitialized buffer with a NUL sentinel, for the parsers.
#ifndef DDC_MESH_FILE_BUFFER_H_
#define DDC_MESH_FILE_BUFFER_H_

#include <cstddef>
#include <memory>
#include <string>

#include "ddcodec/status.h"

namespace ddc::mesh {

// The bytes of one file. data()[size()] is '\0' (a sentinel for scanners; the file itself may
// hold NUL bytes too). Reusable: Read() keeps the allocation when the next file fits.
// text() is where the parsers start: past a UTF-8 byte-order mark (EF BB BF), which Windows
// exporters write before "v ...", "ply" or "OFF". Every format begins with ASCII text, so the
// mark is skipped here, once, rather than in each parser (the OBJ parser would otherwise take
// the first line for an unknown statement and drop a vertex). Byte offsets in binary PLY
// messages count from text().
class FileBuffer {
 public:
  // Replaces the content with the file at path. Errors: kIoError naming the path and the
  // system's reason (missing, unreadable, a folder, read error); kResourceExhausted when the
  // buffer cannot be allocated.
  Status Read(const std::string& path);

  const char* data() const { return data_.get(); }
  size_t size() const { return size_; }
  const char* text() const { return data_.get() + text_offset_; }
  size_t text_size() const { return size_ - text_offset_; }

 private:
  std::unique_ptr<char[]> data_;
  size_t size_ = 0;
  size_t capacity_ = 0;
  size_t text_offset_ = 0;  // 3 after a UTF-8 byte-order mark, else 0
};

}  // namespace ddc::mesh

#endif  // DDC_MESH_FILE_BUFFER_H_
