// SPDX-License-Identifier: Apache-2.0
// The file extensions ddcodec routes to Assimp (IsAssimpPath): those of the formats Debian's
// Assimp 5.2 imports that can carry skeletal, node or morph animation. OBJ, PLY, OFF and glTF
// have readers of their own and are left out; static-only formats (STL, 3MF, STEP, ...) too.
// Free of Assimp's headers, so the build without Assimp lists them as well.
#ifndef DDC_MESH_ASSIMP_EXTENSIONS_H_
#define DDC_MESH_ASSIMP_EXTENSIONS_H_

namespace ddc::mesh {

// Lowercase, with the dot; null-terminated.
inline constexpr const char* kAssimpExtensions[] = {
    ".fbx",     ".dae", ".zae", ".x",   ".ms3d", ".smd", ".vta",   ".md2",    ".md3",
    ".md5mesh", ".mdc", ".mdl", ".3ds", ".ase",  ".ask", ".b3d",   ".bvh",    ".csm",
    ".iqm",     ".irr", ".lws", ".lwo", ".ogex", ".pmx", ".blend", ".assbin", nullptr};

}  // namespace ddc::mesh

#endif  // DDC_MESH_ASSIMP_EXTENSIONS_H_
