// SPDX-License-Identifier: Apache-2.0
// The WebAssembly face of ddc::FrameDecoder, for web/js/ddcodec-worker.js (embind).
// One Decoder holds one opened stream: open() parses, validates and solves it once; frame(f)
// then synthesizes frame f into a buffer that positions() views without copying. Errors are
// returned as strings (empty = success), never thrown across the JS boundary.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ddcodec/decoder.h"
#include "ddcodec/laplacian_kind.h"
#include "ddcodec/order_mode.h"
#include "ddcodec/status.h"

namespace {

class WasmDecoder {
 public:
  // Opens the `size` bytes at wasm address `data` (copied in by the caller; not kept).
  std::string Open(uintptr_t data, uint32_t size) {
    decoder_.reset();
    const auto* bytes = reinterpret_cast<const uint8_t*>(data);
    ddc::Result<ddc::StreamInfo> info = ddc::PeekStreamInfo(bytes, size);
    if (!info.ok()) return info.status().ToString();
    // This build has no threads (no SharedArrayBuffer needed): decode on the calling worker.
    ddc::DecoderOptions options;
    options.threads = 1;
    ddc::Result<ddc::FrameDecoder> opened = ddc::FrameDecoder::Open(bytes, size, {}, options);
    if (!opened.ok()) return opened.status().ToString();
    info_ = info.value();
    decoder_.emplace(std::move(opened).value());
    frame_.assign(size_t{3} * decoder_->num_vertices(), 0.0f);
    return "";
  }

  uint32_t NumFrames() const { return decoder_ ? decoder_->num_frames() : 0; }
  uint32_t NumVertices() const { return decoder_ ? decoder_->num_vertices() : 0; }
  uint32_t NumTriangles() const {
    return decoder_ ? static_cast<uint32_t>(decoder_->triangles().size() / 3) : 0;
  }
  uint32_t FormatVersion() const { return decoder_ ? info_.format_version : 0; }
  uint32_t BasisSize() const { return decoder_ ? info_.basis_size : 0; }
  std::string Laplacian() const { return decoder_ ? ddc::LaplacianKindName(info_.laplacian) : ""; }
  std::string Order() const { return decoder_ ? ddc::OrderModeName(info_.order) : ""; }

  // A view of the triangles (3 indices each), valid until the next open().
  emscripten::val Indices() const {
    if (!decoder_) return emscripten::val::null();
    const std::vector<uint32_t>& triangles = decoder_->triangles();
    return emscripten::val(emscripten::typed_memory_view(triangles.size(), triangles.data()));
  }

  emscripten::val FrameNames() const {
    emscripten::val names = emscripten::val::array();
    if (decoder_) {
      for (const std::string& name : decoder_->frame_names()) names.call<void>("push", name);
    }
    return names;
  }

  // A view of the frame times in seconds (empty when the stream stores none), valid until the
  // next open().
  emscripten::val FrameTimes() const {
    if (!decoder_) return emscripten::val::null();
    const std::vector<double>& times = decoder_->frame_times();
    return emscripten::val(emscripten::typed_memory_view(times.size(), times.data()));
  }

  // Synthesizes frame f into the buffer that positions() views (V x 3 floats).
  std::string Frame(uint32_t f) {
    if (!decoder_) return "no stream is open";
    const ddc::Status status = decoder_->DecodeFrames(f, 1, frame_.data());
    return status.ok() ? "" : status.ToString();
  }

  emscripten::val Positions() const {
    return emscripten::val(emscripten::typed_memory_view(frame_.size(), frame_.data()));
  }

 private:
  std::optional<ddc::FrameDecoder> decoder_;
  ddc::StreamInfo info_;
  std::vector<float> frame_;
};

}  // namespace

EMSCRIPTEN_BINDINGS(ddcodec) {
  emscripten::class_<WasmDecoder>("Decoder")
      .constructor<>()
      .function("open", &WasmDecoder::Open)
      .function("numFrames", &WasmDecoder::NumFrames)
      .function("numVertices", &WasmDecoder::NumVertices)
      .function("numTriangles", &WasmDecoder::NumTriangles)
      .function("formatVersion", &WasmDecoder::FormatVersion)
      .function("basisSize", &WasmDecoder::BasisSize)
      .function("laplacian", &WasmDecoder::Laplacian)
      .function("order", &WasmDecoder::Order)
      .function("indices", &WasmDecoder::Indices)
      .function("frameNames", &WasmDecoder::FrameNames)
      .function("frameTimes", &WasmDecoder::FrameTimes)
      .function("frame", &WasmDecoder::Frame)
      .function("positions", &WasmDecoder::Positions);
}
