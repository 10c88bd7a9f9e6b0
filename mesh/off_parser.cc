// SPDX-License-Identifier: Apache-2.0
// Object File Format (Geomview), ASCII: an optional "OFF" header (prefixes ST, C, N accepted:
// their extra per-vertex values are ignored), a line "V F [E]", V vertex lines "x y z ...",
// F face lines "n i0 ... i(n-1) [color]" with 0-based indices (polygons kept: the reader
// records their sizes; colours, per vertex or per face, are not read). '#' starts a comment; blank
// lines are skipped. 4OFF / nOFF (other dimensions) and binary OFF are refused.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_parsers.h"
#include "mesh/text_scan.h"

namespace ddc::mesh {
Status ParseOff(const char* data, size_t size, const std::string& name,
                std::vector<float>* positions, FaceSink* faces, ParsedFileInfo* info) {
  info->format = MeshFormat::kOff;
  info->attributes = ParsedAttributes();  // polygons only: the reader takes them from the faces
  positions->clear();
  const char* p = data;
  const char* const end = data + size;
  uint32_t line = 1;
  // Moves p to the first token of the next line with content; false at end of file.
  auto next_content_line = [&]() {
    for (;;) {
      const char* q = SkipBlanks(p, end);
      if (q >= end) {
        p = q;
        return false;
      }
      if (*q == '#' || IsLineEnd(*q)) {
        p = SkipLine(q, end);
        ++line;
        continue;
      }
      p = q;
      return true;
    }
  };
  auto finish_line = [&]() {
    p = SkipLine(p, end);
    ++line;
  };
  auto read_count = [&](int64_t* value, const char* what) -> Status {
    p = SkipBlanks(p, end);
    const char* token = p;
    if (!ParseInteger(p, end, value) || (p < end && !EndsToken(*p))) {
      return LineError(name, line,
                       std::string("expected ") + what + ", found " + TokenForMessage(token, end));
    }
    return OkStatus();
  };

  if (!next_content_line()) return LineError(name, line, "empty file");
  bool counts_on_this_line = false;
  if (IsDigit(*p)) {
    counts_on_this_line = true;  // no header keyword: the counts come first
  } else {
    const char* word_end = p;
    while (word_end < end && !IsBlank(*word_end) && !IsLineEnd(*word_end)) ++word_end;
    const std::string_view word(p, static_cast<size_t>(word_end - p));
    const bool is_off =
        word.size() >= 3 && word.substr(word.size() - 3) == "OFF" &&
        word.substr(0, word.size() - 3).find_first_not_of("STCNn4") == std::string_view::npos;
    if (!is_off) {
      return LineError(name, line,
                       "not an OFF file (expected 'OFF', found " + TokenForMessage(p, end) + ")");
    }
    if (word.find_first_of("n4") != std::string_view::npos) {
      return LineError(name, line, "'" + std::string(word) + "': only 3-D OFF is supported");
    }
    p = SkipBlanks(word_end, end);
    if (end - p >= 6 && std::string_view(p, 6) == "BINARY") {
      return LineError(name, line, "binary OFF is not supported");
    }
    counts_on_this_line = !AtLineEnd(p, end);
    if (!counts_on_this_line) finish_line();
  }
  if (!counts_on_this_line && !next_content_line()) {
    return LineError(name, line, "missing the vertex and face counts");
  }
  int64_t num_vertices = 0;
  int64_t num_faces = 0;
  Status status = read_count(&num_vertices, "the vertex count");
  if (!status.ok()) return status;
  status = read_count(&num_faces, "the face count");
  if (!status.ok()) return status;
  if (num_vertices < 0 || num_faces < 0 || num_vertices > UINT32_MAX - 1 ||
      num_faces > UINT32_MAX) {
    return LineError(name, line, "bad vertex or face count");
  }
  // Every vertex needs a line of at least 6 bytes ("0 0 0\n"), every face one of 8.
  const uint64_t remaining = static_cast<uint64_t>(end - p);
  if (static_cast<uint64_t>(num_vertices) > remaining / 6 + 1 ||
      static_cast<uint64_t>(num_faces) > remaining / 8 + 1) {
    return LineError(name, line,
                     "counts " + std::to_string(num_vertices) + " vertices, " +
                         std::to_string(num_faces) + " faces do not fit in the " +
                         std::to_string(remaining) + " bytes that follow");
  }
  finish_line();  // the edge count, if any, is not used

  positions->reserve(static_cast<size_t>(num_vertices) * 3);
  for (int64_t v = 0; v < num_vertices; ++v) {
    if (!next_content_line()) {
      return LineError(name, line,
                       "file ends after " + std::to_string(v) + " of " +
                           std::to_string(num_vertices) + " vertices");
    }
    float xyz[3];
    for (float& coordinate : xyz) {
      p = SkipBlanks(p, end);
      const char* token = p;
      if (AtLineEnd(p, end)) {
        return LineError(name, line, "vertex needs 3 coordinates, found end of line");
      }
      const NumberError error = ParseFloat(p, end, &coordinate);
      if (error != NumberError::kOk) {
        return LineError(
            name, line,
            std::string(NumberErrorText(error)) + ", found " + TokenForMessage(token, end));
      }
    }
    positions->insert(positions->end(), xyz, xyz + 3);
    finish_line();
  }

  std::vector<uint32_t> polygon;
  for (int64_t f = 0; f < num_faces; ++f) {
    if (!next_content_line()) {
      return LineError(
          name, line,
          "file ends after " + std::to_string(f) + " of " + std::to_string(num_faces) + " faces");
    }
    int64_t n = 0;
    status = read_count(&n, "the number of face vertices");
    if (!status.ok()) return status;
    if (n < 3) {
      return LineError(name, line,
                       "face has " + std::to_string(n) + " vertices, at least 3 are needed");
    }
    polygon.clear();
    for (int64_t i = 0; i < n; ++i) {
      p = SkipBlanks(p, end);
      const char* token = p;
      int64_t index = 0;
      if (!ParseInteger(p, end, &index) || (p < end && !EndsToken(*p))) {
        return LineError(name, line,
                         "expected a vertex index, found " + TokenForMessage(token, end));
      }
      if (index < 0 || index > UINT32_MAX - 1) {
        return LineError(name, line, "vertex index " + std::to_string(index) + " out of range");
      }
      polygon.push_back(static_cast<uint32_t>(index));
    }
    if (!faces->Add(polygon.data(), static_cast<uint32_t>(polygon.size()), line)) {
      return LineError(name, line, faces->Mismatch());
    }
    finish_line();  // per-face colors are ignored
  }
  return OkStatus();
}

}  // namespace ddc::mesh
