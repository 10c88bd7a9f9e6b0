// SPDX-License-Identifier: Apache-2.0
// Assimp animation channels evaluated at one time (in ticks): a node's translation, rotation
// and scale (aiNodeAnim) and a mesh's morph weights (aiMeshMorphAnim). Keys are interpolated
// linearly (slerp, shortest arc, for rotations); before the first key and after the last the
// value is that key's (mPreState / mPostState are read as aiAnimBehaviour_CONSTANT whatever
// they say, as glTF clamps). Private to mesh/ (includes Assimp's headers).
#ifndef DDC_MESH_ASSIMP_CHANNELS_H_
#define DDC_MESH_ASSIMP_CHANNELS_H_

#include <assimp/anim.h>
#include <assimp/scene.h>

#include <string>
#include <vector>

#include "ddcodec/status.h"
#include "mesh/mat4.h"

namespace ddc::mesh {

// A node transform as translation, rotation (x, y, z, w) and scale, in double precision.
struct NodeTrs {
  double t[3] = {0, 0, 0};
  double r[4] = {0, 0, 0, 1};
  double s[3] = {1, 1, 1};
};

// aiMatrix4x4 (row-major) as a column-major Mat4.
Mat4 ToMat4(const aiMatrix4x4& m);

// The node's own transform split into T, R, S (aiMatrix4x4::Decompose): what a channel
// without keys of one kind keeps.
NodeTrs DecomposeNodeTransform(const aiNode& node);

// Checks a channel's keys: finite values and times, times non-decreasing. `what` prefixes
// messages ("anim.fbx: animation 'walk' channel 3 'Hips'").
Status CheckNodeChannel(const aiNodeAnim& channel, const std::string& what);
Status CheckMorphChannel(const aiMeshMorphAnim& channel, unsigned num_targets,
                         const std::string& what);

// The channel's value at `ticks`; kinds of keys the channel lacks keep *trs's value.
void EvaluateNodeChannel(const aiNodeAnim& channel, double ticks, NodeTrs* trs);

// The channel's weight of each of the mesh's morph targets at `ticks` (weights->size() is the
// number of targets): per key, a target the key does not list weighs 0.
void EvaluateMorphChannel(const aiMeshMorphAnim& channel, double ticks,
                          std::vector<double>* weights);

}  // namespace ddc::mesh

#endif  // DDC_MESH_ASSIMP_CHANNELS_H_
