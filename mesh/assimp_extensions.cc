// SPDX-License-Identifier: Apache-2.0
// IsAssimpPath, in every build: without Assimp the paths it names still go to
// ReadAssimpAnimation, which then says the library was built without it.
#include "mesh/assimp_extensions.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>

#include "ddcodec/animation_io.h"

namespace ddc {

bool IsAssimpPath(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* const* e = mesh::kAssimpExtensions; *e != nullptr; ++e) {
    const size_t length = std::strlen(*e);
    if (name.size() > length && name.compare(name.size() - length, length, *e) == 0) return true;
  }
  return false;
}

}  // namespace ddc
