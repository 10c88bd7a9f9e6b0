// SPDX-License-Identifier: Apache-2.0
// Writes the hostile streams of tests/codec/hostile_streams.h into a folder, for
// tests/apps/hostile_streams_test.sh: NAME.ddm for each corrupt stream (its expected message
// piece in NAME.expect), many-frames.ddm and metadata.ddm. Usage: make_hostile_streams DIR
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "tests/codec/hostile_streams.h"

namespace {

bool WriteFile(const std::string& path, const void* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

bool WriteStream(const std::string& dir, const std::string& name,
                 const std::vector<uint8_t>& bytes) {
  return WriteFile(dir + "/" + name + ".ddm", bytes.data(), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_hostile_streams DIR\n");
    return 1;
  }
  const std::string dir = argv[1];
  try {
    for (const ddc::test::HostileStream& h : ddc::test::CorruptHostileStreams()) {
      if (!WriteStream(dir, h.name, h.bytes) ||
          !WriteFile(dir + "/" + h.name + ".expect", h.message.data(), h.message.size())) {
        std::fprintf(stderr, "make_hostile_streams: cannot write %s in %s\n", h.name.c_str(),
                     dir.c_str());
        return 1;
      }
    }
    if (!WriteStream(dir, "many-frames", ddc::test::ManyFrameStream()) ||
        !WriteStream(dir, "metadata", ddc::test::HostileMetadataStream()) ||
        !WriteStream(dir, "valid", ddc::test::SmallStreamParts(10).Bytes())) {
      std::fprintf(stderr, "make_hostile_streams: cannot write into %s\n", dir.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_hostile_streams: %s\n", e.what());
    return 1;
  }
  return 0;
}
