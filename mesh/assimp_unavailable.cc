// SPDX-License-Identifier: Apache-2.0
// ReadAssimpAnimation in a build without Assimp (DDC_WITH_ASSIMP=OFF): the API exists, every
// call says why it cannot work.
#include <string>

#include "base/status_builders.h"
#include "ddcodec/animation_io.h"

namespace ddc {

bool HasAssimpSupport() { return false; }

Result<AnimationReadResult> ReadAssimpAnimation(const std::string& path, const AssimpReadOptions&) {
  return InvalidArgument(path +
                         ": this ddcodec was built without Assimp (DDC_WITH_ASSIMP=OFF), "
                         "so FBX, Collada and the other Assimp formats cannot be read");
}

}  // namespace ddc
