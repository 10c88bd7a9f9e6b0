// SPDX-License-Identifier: Apache-2.0
// Hostile headers (issue 11, item 4): streams whose header or chunk headers declare huge
// vertex, triangle, frame, basis or face counts over tiny payloads. They must be rejected
// (kLimitExceeded above DecoderLimits; kTruncated or kCorruptData within them) before anything
// is sized from the declared counts. Every stream here has valid checksums (rebuilt with
// ContainerWriter), so it is the decoder's own checks that are tested, not the container's.
//
// Allocations are counted for the whole test binary: operator new is replaced, and malloc,
// calloc, realloc, aligned_alloc and posix_memalign are wrapped at link time (-Wl,--wrap, see
// CMakeLists.txt), which covers Eigen's storage in the statically linked library. Allocations
// inside shared libraries (Draco, CHOLMOD, zstd) are not seen; none of these streams reach them
// with large sizes.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "bitstream/byte_io.h"
#include "bitstream/container_reader.h"
#include "bitstream/container_writer.h"
#include "codec/chunk_ids_shared.h"
#include "codec/integer_columns_decoder.h"
#include "codec/stream_parameters_shared.h"
#include "ddcodec/decoder.h"
#include "ddcodec/encoder.h"
#include "ddcodec/inspect.h"
#include "ddcodec/procedural.h"
#include "tests/codec/hostile_streams.h"

// ---- Allocation accounting -------------------------------------------------------------
namespace {
std::atomic<bool> g_counting{false};
std::atomic<uint64_t> g_requested_bytes{0};  // sum of all requests while counting
std::atomic<uint64_t> g_largest_request{0};

void Note(size_t n) {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  g_requested_bytes.fetch_add(n, std::memory_order_relaxed);
  uint64_t largest = g_largest_request.load(std::memory_order_relaxed);
  while (n > largest && !g_largest_request.compare_exchange_weak(largest, n)) {
  }
}
}  // namespace

extern "C" {
void* __real_malloc(size_t n);
void* __real_calloc(size_t count, size_t n);
void* __real_realloc(void* p, size_t n);
void* __real_aligned_alloc(size_t alignment, size_t n);
int __real_posix_memalign(void** p, size_t alignment, size_t n);
void* __wrap_malloc(size_t n) {
  Note(n);
  return __real_malloc(n);
}
void* __wrap_calloc(size_t count, size_t n) {
  Note(count * n);
  return __real_calloc(count, n);
}
void* __wrap_realloc(void* p, size_t n) {
  Note(n);
  return __real_realloc(p, n);
}
void* __wrap_aligned_alloc(size_t alignment, size_t n) {
  Note(n);
  return __real_aligned_alloc(alignment, n);
}
int __wrap_posix_memalign(void** p, size_t alignment, size_t n) {
  Note(n);
  return __real_posix_memalign(p, alignment, n);
}
}

// Every operator new of this binary goes through (the wrapped) malloc.
void* operator new(size_t n) {
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t n) { return operator new(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept { return std::malloc(n == 0 ? 1 : n); }
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace ddc {
namespace {

using bitstream::ContainerHeader;

// Bytes requested while `f` runs.
struct Allocations {
  uint64_t total = 0;
  uint64_t largest = 0;
};
template <typename F>
Allocations Count(F&& f) {
  g_requested_bytes = 0;
  g_largest_request = 0;
  g_counting = true;
  f();
  g_counting = false;
  return {g_requested_bytes.load(), g_largest_request.load()};
}

struct Chunk {
  uint32_t id;
  uint32_t flags;
  std::vector<uint8_t> payload;
};

struct Stream {
  ContainerHeader header;
  std::vector<Chunk> chunks;

  std::vector<uint8_t> Bytes() const {
    bitstream::ContainerWriter writer(header);
    for (const Chunk& c : chunks) EXPECT_TRUE(writer.AddChunk(c.id, c.flags, c.payload).ok());
    return writer.Finish();
  }
  std::vector<uint8_t>& Payload(codec::ChunkId id) {
    for (Chunk& c : chunks) {
      if (c.id == static_cast<uint32_t>(id)) return c.payload;
    }
    ADD_FAILURE() << "no chunk " << static_cast<uint32_t>(id);
    return chunks.front().payload;
  }
};

// A real, small stream (a tube of 23 vertices, 4 frames, r = 2, Tutte Laplacian: no laplacian
// chunk) taken apart into its header and chunks.
Stream SmallStream(OrderMode keep_order = OrderMode::kAll) {
  ProceduralOptions p;
  p.frames = 4;
  p.resolution = 3;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  EXPECT_TRUE(animation.ok());
  EncoderOptions options;
  options.laplacian = LaplacianKind::kTutte;
  options.basis_size = 2;
  options.keep_order = keep_order;
  options.threads = 1;
  Result<EncodedStream> encoded = Encode(animation.value(), options);
  EXPECT_TRUE(encoded.ok()) << encoded.status().ToString();
  const std::vector<uint8_t>& bytes = encoded.value().bytes;
  Result<bitstream::ContainerView> view =
      bitstream::ReadContainer(bytes.data(), bytes.size(), {}, {1, 2, 3, 4, 5, 6, 7});
  EXPECT_TRUE(view.ok());
  Stream s;
  s.header = view.value().header;
  for (const bitstream::ChunkView& c : view.value().chunks) {
    s.chunks.push_back({c.id, c.flags, std::vector<uint8_t>(c.data, c.data + c.size)});
  }
  return s;
}

DecoderLimits SmallLimits() {
  DecoderLimits limits;
  limits.max_vertices = 1000;
  limits.max_triangles = 2000;
  limits.max_frames = 100;
  limits.max_basis_size = 16;
  limits.max_output_bytes = 1 << 20;
  return limits;
}

// Decode and DecodeFrames fail with `code` and, with InspectStream and ReadStreamMetadata run
// too, request fewer than `max_bytes` in all.
// With container_level, InspectStream and ReadStreamMetadata must fail with `code` too (they
// check the header's counts, not the output or working-memory products).
void ExpectRejectedCheaply(const std::vector<uint8_t>& bytes, const DecoderLimits& limits,
                           StatusCode code, uint64_t max_bytes, const std::string& what,
                           bool container_level = false) {
  Status decode, frames, inspect, metadata;
  const Allocations a = Count([&] {
    decode = Decode(bytes.data(), bytes.size(), limits).status();
    frames = DecodeFrames(bytes.data(), bytes.size(), 0, 1, limits).status();
    inspect = InspectStream(bytes.data(), bytes.size(), limits).status();
    metadata = ReadStreamMetadata(bytes.data(), bytes.size(), limits).status();
  });
  EXPECT_EQ(decode.code(), code) << what << ": " << decode.ToString();
  EXPECT_EQ(frames.code(), code) << what << ": " << frames.ToString();
  if (container_level) {
    EXPECT_EQ(inspect.code(), code) << what << ": " << inspect.ToString();
    EXPECT_EQ(metadata.code(), code) << what << ": " << metadata.ToString();
  }
  EXPECT_LT(a.total, max_bytes) << what << ": " << a.total << " bytes requested, largest "
                                << a.largest;
}

TEST(HostileHeaderTest, AllocationCounterSeesEigenAndStandardContainers) {
  // The accounting itself: a test that cannot fail is a defect.
  const Allocations a = Count([] {
    std::vector<int32_t> v(1000);
    Eigen::MatrixXd m(100, 10);
    m.setZero();
    ASSERT_EQ(v.size() + static_cast<size_t>(m.size()), 2000u);
  });
  EXPECT_GE(a.total, 1000 * 4 + 1000 * 8);
  EXPECT_GE(a.largest, 1000u * 8);
}

TEST(HostileHeaderTest, SmallStreamDecodesWithSmallLimits) {
  const std::vector<uint8_t> bytes = SmallStream().Bytes();
  EXPECT_TRUE(Decode(bytes.data(), bytes.size(), SmallLimits()).ok());
}

TEST(HostileHeaderTest, CountsAboveTheLimitsAreRejectedBeforeAllocating) {
  const DecoderLimits limits = SmallLimits();
  struct Case {
    const char* what;
    uint32_t ContainerHeader::*field;
    uint32_t value;
  };
  const Case cases[] = {
      {"vertices", &ContainerHeader::num_vertices, limits.max_vertices + 1},
      {"vertices 2^32-1", &ContainerHeader::num_vertices, 0xFFFFFFFFu},
      {"triangles", &ContainerHeader::num_triangles, limits.max_triangles + 1},
      {"triangles 2^32-1", &ContainerHeader::num_triangles, 0xFFFFFFFFu},
      {"frames", &ContainerHeader::num_frames, limits.max_frames + 1},
      {"frames 2^32-1", &ContainerHeader::num_frames, 0xFFFFFFFFu},
      {"basis", &ContainerHeader::basis_size, limits.max_basis_size + 1},
      {"basis 2^32-1", &ContainerHeader::basis_size, 0xFFFFFFFFu},
  };
  for (const Case& c : cases) {
    Stream s = SmallStream();
    s.header.*c.field = c.value;
    ExpectRejectedCheaply(s.Bytes(), limits, StatusCode::kLimitExceeded, 64 << 10, c.what, true);
  }
}

TEST(HostileHeaderTest, OutputAndWorkingMemoryAboveTheLimitAreRejectedBeforeAllocating) {
  // Each count within its own limit, their product above max_output_bytes: 1000 vertices x
  // 100 frames x 12 bytes = 1.2 MB > 1 MiB.
  Stream s = SmallStream();
  s.header.num_vertices = 1000;
  s.header.num_frames = 100;
  ExpectRejectedCheaply(s.Bytes(), SmallLimits(), StatusCode::kLimitExceeded, 64 << 10, "output");

  // Working memory (V + 3F) x r doubles above 4 x max_output_bytes + 1 GiB with default limits:
  // F = 2^20 frames (12 MiB of output for V = 3) and r = 4096 is 96 GiB of basis.
  Stream big = SmallStream();
  big.header.num_vertices = 3;
  big.header.num_triangles = 1;
  big.header.num_frames = 1u << 20;
  big.header.basis_size = 4096;
  ExpectRejectedCheaply(big.Bytes(), DecoderLimits(), StatusCode::kLimitExceeded, 64 << 10,
                        "working memory");
}

TEST(HostileHeaderTest, HugeDeclaredMeshOverTinyPayloadIsCorruptWithoutLargeAllocations) {
  // Within the default limits (2^24 vertices, 2^25 triangles); the real connectivity chunk
  // declares 23 vertices, so the mismatch is found after decoding 23 vertices' worth.
  Stream s = SmallStream();
  s.header.num_vertices = (1u << 24) - 1;
  s.header.num_triangles = 1u << 25;
  ExpectRejectedCheaply(s.Bytes(), DecoderLimits(), StatusCode::kCorruptData, 1 << 20, "mesh");
}

TEST(HostileHeaderTest, HugeDeclaredBasisOverTinyPayloadFailsWithoutLargeAllocations) {
  // F = 65536 frames and r = 4096 pass every default limit (3 V F floats of output are 2.25
  // MiB, (V + 3F) r doubles 6 GiB < 17 GiB): the basis alone would be 3F x r = 805 M values
  // (3 GiB) if sized from the header. The payload is the real 4-frame basis, far too short:
  // the decoder may allocate the mean (3F values) and the first basis vector it fails on.
  Stream s = SmallStream();
  s.header.num_frames = 1u << 16;
  s.header.basis_size = 4096;
  const std::vector<uint8_t> bytes = s.Bytes();
  Status status;
  const Allocations a = Count([&] { status = Decode(bytes.data(), bytes.size()).status(); });
  EXPECT_TRUE(status.code() == StatusCode::kTruncated || status.code() == StatusCode::kCorruptData)
      << status.ToString();
  const uint64_t vector_bytes = 3 * uint64_t{1 << 16} * sizeof(int32_t);
  EXPECT_LT(a.total, 8 * vector_bytes) << "largest request " << a.largest;
}

TEST(HostileHeaderTest, HugeDeclaredCoefficientsOverTinyPayloadFailWithoutLargeAllocations) {
  // The δ and anchor columns (rows x cols integers) are range-coded with adaptive models, so
  // their payload size does not bound rows x cols: they grow as they decode, and a 2-byte
  // payload declared as 2^20 x 4096 values (16 GiB) fails at its first column.
  const std::vector<uint8_t> payload = {0x00, 0x00};
  bitstream::ByteReader in(payload.data(), payload.size());
  Status status;
  const Allocations a = Count([&] {
    status = codec::DecodeIntegerColumns(&in, 1 << 20, 4096, codec::ColumnContexts::kPreviousColumn)
                 .status();
  });
  EXPECT_TRUE(status.code() == StatusCode::kTruncated || status.code() == StatusCode::kCorruptData)
      << status.ToString();
  EXPECT_LT(a.total, 3 * (uint64_t{1} << 20) * sizeof(int32_t)) << "largest request " << a.largest;
}

TEST(HostileHeaderTest, HugeDeclaredSideFacesOverTinyPayloadAreTruncatedBeforeAllocating) {
  // A hand-made connectivity chunk (unordered, no Draco): 2^24 - 1 vertices and 2^25 side
  // faces, 8 bytes of side stream. Every corner costs at least 23 bits, so 2^25 faces need
  // 290 MB of stream; the corner array (400 MB) must not be allocated.
  Stream s = SmallStream(OrderMode::kNone);
  const uint32_t V = (1u << 24) - 1, T = 1u << 25;
  s.header.num_vertices = V;
  s.header.num_triangles = T;
  bitstream::ByteWriter connectivity;
  connectivity.WriteU8(0);  // flags: unordered, no Draco
  connectivity.WriteVarint(V);
  connectivity.WriteVarint(T);
  connectivity.WriteVarint(0);  // vertex stream size
  connectivity.WriteVarint(0);  // face stream size
  connectivity.WriteVarint(8);  // side stream size
  for (int i = 0; i < 8; ++i) connectivity.WriteU8(0x5A);
  s.Payload(codec::ChunkId::kConnectivity) = connectivity.Take();
  ExpectRejectedCheaply(s.Bytes(), DecoderLimits(), StatusCode::kTruncated, 1 << 20, "side faces");
}

TEST(HostileHeaderTest, MetadataDeclaringHugeContentIsRejectedBeforeDecompressing) {
  // A zstd frame header declaring 2^40 bytes of content (single segment, 8-byte content size)
  // followed by an empty raw last block. The decoder never allocates the declared size.
  Stream s = SmallStream();
  std::vector<uint8_t>& metadata = s.Payload(codec::ChunkId::kMetadata);
  metadata = {0x28, 0xB5, 0x2F, 0xFD,  // magic
              0xE0,                    // descriptor: content size 8 bytes, single segment
              0,    0,    0,    0,    0, 1, 0, 0,  // content size 2^40
              0x01, 0x00, 0x00};                   // last raw block of 0 bytes
  const std::vector<uint8_t> bytes = s.Bytes();
  Status decode, metadata_status;
  const Allocations a = Count([&] {
    decode = Decode(bytes.data(), bytes.size()).status();
    metadata_status = ReadStreamMetadata(bytes.data(), bytes.size()).status();
  });
  EXPECT_FALSE(decode.ok());
  EXPECT_FALSE(metadata_status.ok());
  EXPECT_LT(a.largest, 1u << 20) << a.largest;
}

// ---- Hostile streams (issue 16, section 3) ------------------------------------------------
// Valid checksums, invalid content: every entry point must say kCorruptData.

bool Mentions(const Status& status, const std::string& piece) {
  return status.message().find(piece) != std::string::npos;
}

TEST(HostileStreamTest, EveryRepeatedKnownChunkIsRejectedByEveryReader) {
  const Stream original = SmallStream();
  for (size_t i = 0; i < original.chunks.size(); ++i) {
    Stream s = original;
    s.chunks.push_back(s.chunks[i]);  // a second copy, last: the reader used to take the first
    const std::vector<uint8_t> b = s.Bytes();
    const std::string what = "repeated id " + std::to_string(original.chunks[i].id);
    for (const Status& status :
         {Decode(b.data(), b.size()).status(), InspectStream(b.data(), b.size()).status(),
          ReadStreamMetadata(b.data(), b.size()).status()}) {
      EXPECT_EQ(status.code(), StatusCode::kCorruptData) << what << ": " << status.ToString();
      EXPECT_TRUE(Mentions(status, "repeats chunk")) << what << ": " << status.ToString();
    }
  }
}

TEST(HostileStreamTest, EveryKnownChunkMustCarryTheRequiredFlagTheFormatGivesIt) {
  const Stream original = SmallStream();
  for (size_t i = 0; i < original.chunks.size(); ++i) {
    Stream s = original;
    s.chunks[i].flags ^= bitstream::kChunkRequired;
    const std::vector<uint8_t> b = s.Bytes();
    const std::string what = "id " + std::to_string(original.chunks[i].id) + " flags " +
                             std::to_string(s.chunks[i].flags);
    for (const Status& status :
         {Decode(b.data(), b.size()).status(), InspectStream(b.data(), b.size()).status(),
          ReadStreamMetadata(b.data(), b.size()).status()}) {
      EXPECT_EQ(status.code(), StatusCode::kCorruptData) << what << ": " << status.ToString();
      EXPECT_TRUE(Mentions(status, "required flag")) << what << ": " << status.ToString();
    }
  }
  // Reserved flag bits stay ignored (FORMAT.md: written as 0, ignored by readers).
  Stream reserved = original;
  for (Chunk& c : reserved.chunks) c.flags |= 0x80000000u;
  const std::vector<uint8_t> b = reserved.Bytes();
  EXPECT_TRUE(Decode(b.data(), b.size()).ok());
}

TEST(HostileStreamTest, EncoderRefusesFrameNamesItsDecoderWouldRefuse) {
  ProceduralOptions p;
  p.frames = 3;
  p.resolution = 3;
  Result<AnimatedMesh> animation = MakeProceduralAnimation(ProceduralKind::kTube, p);
  ASSERT_TRUE(animation.ok());
  EncoderOptions options;
  options.laplacian = LaplacianKind::kTutte;
  options.basis_size = 2;
  options.threads = 1;
  for (const std::vector<std::string>& names :
       std::vector<std::vector<std::string>>{{"a", "b", "../x"},
                                             {".a", "b", "c"},
                                             {"a", "b/c", "d"},
                                             {"a", "", "c"},
                                             {"a", "b\x1b", "c"},
                                             {"c", "b", "a"}}) {
    animation.value().frame_names = names;
    const Status status = Encode(animation.value(), options).status();
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << names[1] << ": " << status.ToString();
  }
  animation.value().frame_names = {"f1", "f2", "f10"};  // natural order
  EXPECT_TRUE(Encode(animation.value(), options).ok());
}

TEST(HostileStreamTest, EveryCorruptStreamIsCorruptDataFromEveryDecodingEntryPoint) {
  for (const test::HostileStream& h : test::CorruptHostileStreams()) {
    const std::vector<uint8_t>& b = h.bytes;
    const Status decode = Decode(b.data(), b.size()).status();
    EXPECT_EQ(decode.code(), StatusCode::kCorruptData) << h.name << ": " << decode.ToString();
    EXPECT_TRUE(Mentions(decode, h.message)) << h.name << ": " << decode.ToString();
    const Status frames = DecodeFrames(b.data(), b.size(), 0, 1).status();
    EXPECT_EQ(frames.code(), StatusCode::kCorruptData) << h.name << ": " << frames.ToString();
    // A FrameDecoder may open a stream whose frames overflow; it must not hand one out.
    Result<FrameDecoder> decoder = FrameDecoder::Open(b.data(), b.size());
    if (decoder.ok()) {
      std::vector<float> positions(size_t{decoder.value().num_vertices()} * 3);
      const Status frame = decoder.value().DecodeFrames(0, 1, positions.data());
      EXPECT_EQ(frame.code(), StatusCode::kCorruptData) << h.name << ": " << frame.ToString();
    } else {
      EXPECT_EQ(decoder.status().code(), StatusCode::kCorruptData)
          << h.name << ": " << decoder.status().ToString();
    }
  }
}

TEST(HostileStreamTest, ReadStreamFrameNamesRefusesTheNamesDecodeRefuses) {
  size_t checked = 0;
  for (const test::HostileStream& h : test::CorruptHostileStreams()) {
    if (h.name.rfind("name-", 0) != 0) continue;
    ++checked;
    const Status names = ReadStreamFrameNames(h.bytes.data(), h.bytes.size()).status();
    EXPECT_EQ(names.code(), StatusCode::kCorruptData) << h.name << ": " << names.ToString();
    EXPECT_TRUE(Mentions(names, h.message)) << h.name << ": " << names.ToString();
    // The rest of the metadata still reads.
    EXPECT_TRUE(ReadStreamMetadata(h.bytes.data(), h.bytes.size()).ok()) << h.name;
  }
  EXPECT_GE(checked, 6u);

  test::StreamParts parts = test::SmallStreamParts(4);
  parts.SetFrameNames({"a", "b", "c"});
  const std::vector<uint8_t> three_names = parts.Bytes();
  const Status count = ReadStreamFrameNames(three_names.data(), three_names.size()).status();
  EXPECT_EQ(count.code(), StatusCode::kCorruptData) << count.ToString();
  EXPECT_TRUE(Mentions(count, "3 frame names for 4 frames")) << count.ToString();
}

TEST(HostileStreamTest, ReadStreamFrameTimesRefusesTheTimesDecodeRefuses) {
  size_t checked = 0;
  for (const test::HostileStream& h : test::CorruptHostileStreams()) {
    if (h.name.rfind("times-", 0) != 0) continue;
    ++checked;
    const Status times = ReadStreamFrameTimes(h.bytes.data(), h.bytes.size()).status();
    EXPECT_EQ(times.code(), StatusCode::kCorruptData) << h.name << ": " << times.ToString();
    EXPECT_TRUE(Mentions(times, h.message)) << h.name << ": " << times.ToString();
    EXPECT_TRUE(ReadStreamMetadata(h.bytes.data(), h.bytes.size()).ok()) << h.name;
    EXPECT_TRUE(ReadStreamFrameNames(h.bytes.data(), h.bytes.size()).ok()) << h.name;
  }
  EXPECT_GE(checked, 10u);
}

TEST(HostileStreamTest, HostileStreamsAreSmallVariationsOfAValidOne) {
  // The crafted streams differ from a decodable one only in what they test.
  const std::vector<uint8_t> valid = test::SmallStreamParts().Bytes();
  EXPECT_TRUE(Decode(valid.data(), valid.size()).ok());
  EXPECT_GE(test::CorruptHostileStreams().size(), 15u);
}

TEST(HostileStreamTest, ParameterBoundsAreTheDocumentedPowersOfTwo) {
  struct Case {
    const char* what;
    double codec::StreamParameters::*field;
    int lo, hi;
  };
  const Case cases[] = {
      {"mean step", &codec::StreamParameters::mean_step, codec::kMinStepExponent,
       codec::kMaxMeanStepExponent},
      {"delta step", &codec::StreamParameters::delta_step, codec::kMinStepExponent,
       codec::kMaxDeltaStepExponent},
      {"anchor weight", &codec::StreamParameters::anchor_weight, -codec::kMaxAnchorWeightExponent,
       codec::kMaxAnchorWeightExponent},
  };
  EXPECT_EQ(codec::kMinStepExponent, -126);
  EXPECT_EQ(codec::kMaxMeanStepExponent, 99);
  EXPECT_EQ(codec::kMaxDeltaStepExponent, 97);
  EXPECT_EQ(codec::kMaxAnchorWeightExponent, 32);
  for (const Case& c : cases) {
    const test::StreamParts original = test::SmallStreamParts();
    const auto parse = [&](double value) {
      test::StreamParts s = original;
      codec::StreamParameters p = s.Parameters();
      p.*c.field = value;
      s.SetParameters(p);
      const std::vector<uint8_t> payload = s.Find(codec::ChunkId::kParameters)->payload;
      return codec::ParseStreamParameters(payload.data(), payload.size(), LaplacianKind::kTutte,
                                          s.header.num_vertices, s.header.format_version)
          .status();
    };
    EXPECT_TRUE(parse(std::ldexp(1.0, c.lo)).ok()) << c.what << " 2^" << c.lo;
    EXPECT_TRUE(parse(std::ldexp(1.0, c.hi)).ok()) << c.what << " 2^" << c.hi;
    for (double bad : {std::ldexp(1.0, c.lo - 1), std::ldexp(1.0, c.hi + 1), 1e300}) {
      const Status status = parse(bad);
      EXPECT_EQ(status.code(), StatusCode::kCorruptData) << c.what << " " << bad;
      EXPECT_TRUE(Mentions(status, c.what)) << status.ToString();
    }
  }
}

TEST(HostileStreamTest, ManyFramesInAFewHundredBytesAreRefusedCheaplyByAFrameLimit) {
  const std::vector<uint8_t> bytes = test::ManyFrameStream();
  EXPECT_LT(bytes.size(), 1024u) << "the amplification example of docs/FORMAT.md";
  DecoderLimits limits;
  limits.max_frames = 1u << 16;  // the tools' default --max-frames
  ExpectRejectedCheaply(bytes, limits, StatusCode::kLimitExceeded, 64 << 10, "2^20 frames", true);
  // The same stream is valid: with 2^12 frames it decodes, every frame all zeros.
  const std::vector<uint8_t> small = test::ManyFrameStream(1u << 12);
  Result<AnimatedMesh> decoded = Decode(small.data(), small.size());
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  EXPECT_EQ(decoded.value().num_frames, 1u << 12);
}

}  // namespace
}  // namespace ddc

namespace ddc::test {
namespace {

// Every damaged byte and every truncation of a real attributes chunk (polygons, per-corner
// texture coordinates with a seam, colours, groups), re-framed with valid checksums so the
// payload decoder itself meets the damage: an error or some valid attributes, never a crash
// (the sanitizer build runs this too).
TEST(HostileStreamTest, DamagedAttributePayloadsDecodeOrFailCleanly) {
  ProceduralOptions options;
  options.frames = 4;
  options.resolution = 3;
  AnimatedMesh tube = MakeProceduralAnimation(ProceduralKind::kTube, options).value();
  MeshAttributes& a = tube.attributes;
  for (size_t t = 0; t < tube.num_triangles();) {
    const uint32_t* p = &tube.triangles[3 * t];
    const bool quad = t + 1 < tube.num_triangles() && p[3] == p[0] && p[4] == p[2];
    a.polygon_sizes.push_back(quad ? 4 : 3);
    t += quad ? 2 : 1;
  }
  for (uint32_t v = 0; v < 2 * tube.num_vertices; ++v) {
    a.texcoords.insert(a.texcoords.end(), {0.01f * static_cast<float>(v), 0.5f});
  }
  for (size_t c = 0; c < tube.triangles.size(); ++c) {
    a.texcoord_indices.push_back(tube.triangles[c] + (c % 7 == 0 ? tube.num_vertices : 0));
  }
  a.color_channels = 3;
  a.colors.assign(size_t{tube.num_vertices} * 3, 0.25f);
  a.group_names = {"a", "b", "c"};
  for (size_t t = 0; t < tube.num_triangles(); ++t) a.face_groups.push_back(t % 3 == 0 ? 2 : 0);
  ASSERT_TRUE(ValidateAnimation(tube).ok()) << ValidateAnimation(tube).ToString();
  EncoderOptions encoder;
  encoder.laplacian = LaplacianKind::kTutte;
  encoder.basis_size = 2;
  encoder.threads = 1;
  encoder.keep_order = OrderMode::kVertices;
  const Result<EncodedStream> stream = Encode(tube, encoder);
  ASSERT_TRUE(stream.ok()) << stream.status().ToString();
  const StreamParts parts = PartsOf(stream.value().bytes);
  size_t chunk = 0;
  while (parts.chunks[chunk].id != static_cast<uint32_t>(codec::ChunkId::kAttributes)) ++chunk;
  const std::vector<uint8_t>& payload = parts.chunks[chunk].payload;
  {
    const Result<AnimatedMesh> intact =
        Decode(stream.value().bytes.data(), stream.value().bytes.size());
    ASSERT_TRUE(intact.ok());
    EXPECT_FALSE(intact.value().attributes.polygon_sizes.empty());
  }
  size_t failures = 0;
  size_t tries = 0;
  auto attempt = [&](const std::vector<uint8_t>& damaged) {
    StreamParts s = parts;
    s.chunks[chunk].payload = damaged;
    const std::vector<uint8_t> bytes = s.Bytes();
    const Result<AnimatedMesh> decoded = Decode(bytes.data(), bytes.size());
    ++tries;
    if (!decoded.ok()) {
      ++failures;
      // A field running past the payload's end is kTruncated, as in the other payloads.
      EXPECT_TRUE(decoded.status().code() == StatusCode::kCorruptData ||
                  decoded.status().code() == StatusCode::kTruncated)
          << decoded.status().ToString();
    } else {
      EXPECT_TRUE(ValidateAnimation(decoded.value()).ok());
    }
  };
  for (size_t i = 0; i < payload.size(); ++i) {
    for (const uint8_t mask : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xff}}) {
      std::vector<uint8_t> damaged = payload;
      damaged[i] ^= mask;
      attempt(damaged);
    }
  }
  for (size_t n = 0; n < payload.size(); ++n) {
    attempt(std::vector<uint8_t>(payload.begin(), payload.begin() + n));
  }
  // Most damage is caught; some flips only change a value (a colour, a label) validly.
  EXPECT_GT(failures, tries / 2);
}

}  // namespace
}  // namespace ddc::test
