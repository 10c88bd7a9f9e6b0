// SPDX-License-Identifier: Apache-2.0
// The few 4x4 matrix operations scene readers need (glTF node transforms and skins, Assimp's
// node hierarchy and bones), in double precision. Free of any importer's headers.
#ifndef DDC_MESH_MAT4_H_
#define DDC_MESH_MAT4_H_

#include <array>

namespace ddc::mesh {

// Column-major 4x4 matrix, as glTF stores them: element (row, col) is m[col * 4 + row].
using Mat4 = std::array<double, 16>;
Mat4 Identity4();
Mat4 Multiply(const Mat4& a, const Mat4& b);
// translation, rotation (x, y, z, w unit quaternion), scale -> T * R * S.
Mat4 ComposeTrs(const double t[3], const double q[4], const double s[3]);
void TransformPoint(const Mat4& m, const float in[3], double out[3]);

}  // namespace ddc::mesh

#endif  // DDC_MESH_MAT4_H_
