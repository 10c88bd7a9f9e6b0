// SPDX-License-Identifier: Apache-2.0
// A player: links ddcodec::decoder alone and decodes the stream named on its command line.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "ddcodec/decoder.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: decoder_consumer STREAM.ddm\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  const ddc::Result<ddc::AnimatedMesh> decoded = ddc::Decode(bytes.data(), bytes.size());
  if (!decoded.ok()) {
    std::fprintf(stderr, "decoder_consumer: %s: %s\n", argv[1],
                 decoded.status().ToString().c_str());
    return 1;
  }
  std::printf("decoder_consumer: %u frames of %u vertices\n", decoded.value().num_frames,
              decoded.value().num_vertices);
  return 0;
}
