// SPDX-License-Identifier: Apache-2.0
#include <string>

#include "ddcodec/animation_io.h"

namespace ddc {

const char* MeshFormatName(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj:
      return "obj";
    case MeshFormat::kPlyBinaryLittleEndian:
      return "ply";
    case MeshFormat::kPlyAscii:
      return "ply-ascii";
    case MeshFormat::kPlyBinaryBigEndian:
      return "ply-be";
    case MeshFormat::kOff:
      return "off";
  }
  return "unknown";
}

Result<MeshFormat> ParseMeshFormat(const std::string& name) {
  if (name == "obj") return MeshFormat::kObj;
  if (name == "ply" || name == "ply-le") return MeshFormat::kPlyBinaryLittleEndian;
  if (name == "ply-ascii") return MeshFormat::kPlyAscii;
  if (name == "ply-be") return MeshFormat::kPlyBinaryBigEndian;
  if (name == "off") return MeshFormat::kOff;
  return Status(StatusCode::kInvalidArgument,
                "unknown mesh format '" + name + "' (expected obj, ply, ply-ascii, ply-be or off)");
}

const char* MeshFormatExtension(MeshFormat format) {
  switch (format) {
    case MeshFormat::kObj:
      return "obj";
    case MeshFormat::kPlyBinaryLittleEndian:
    case MeshFormat::kPlyAscii:
    case MeshFormat::kPlyBinaryBigEndian:
      return "ply";
    case MeshFormat::kOff:
      return "off";
  }
  return "obj";
}

}  // namespace ddc
