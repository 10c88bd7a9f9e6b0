// SPDX-License-Identifier: Apache-2.0
// Key interpolation of Assimp's node and morph channels (mesh/assimp_channels.h).
#include "mesh/assimp_channels.h"

#include <cmath>
#include <cstddef>

#include "base/status_builders.h"
#include "base/status_macros.h"

namespace ddc::mesh {
namespace {

// The keys around `ticks`: keys[*lo] and keys[*hi] with weight *u of the second (clamped).
template <typename Key>
void Bracket(const Key* keys, unsigned count, double ticks, unsigned* lo, unsigned* hi, double* u) {
  *lo = *hi = 0;
  *u = 0;
  if (count == 0 || ticks <= keys[0].mTime) return;
  if (ticks >= keys[count - 1].mTime) {
    *lo = *hi = count - 1;
    return;
  }
  unsigned a = 0, b = count - 1;  // keys[a].mTime < ticks < keys[b].mTime
  while (b - a > 1) {
    const unsigned mid = a + (b - a) / 2;
    (keys[mid].mTime <= ticks ? a : b) = mid;
  }
  *lo = a;
  *hi = b;
  const double span = keys[b].mTime - keys[a].mTime;
  *u = span > 0 ? (ticks - keys[a].mTime) / span : 0;
}

void LerpVector(const aiVectorKey* keys, unsigned count, double ticks, double out[3]) {
  unsigned lo, hi;
  double u;
  Bracket(keys, count, ticks, &lo, &hi, &u);
  const aiVector3D& a = keys[lo].mValue;
  const aiVector3D& b = keys[hi].mValue;
  out[0] = a.x + (double{b.x} - a.x) * u;
  out[1] = a.y + (double{b.y} - a.y) * u;
  out[2] = a.z + (double{b.z} - a.z) * u;
}

// Spherical interpolation along the shorter arc, normalized; linear when nearly parallel.
void SlerpQuaternion(const aiQuatKey* keys, unsigned count, double ticks, double out[4]) {
  unsigned lo, hi;
  double u;
  Bracket(keys, count, ticks, &lo, &hi, &u);
  const aiQuaternion& qa = keys[lo].mValue;
  const aiQuaternion& qb = keys[hi].mValue;
  const double a[4] = {qa.x, qa.y, qa.z, qa.w};
  double b[4] = {qb.x, qb.y, qb.z, qb.w};
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (dot < 0) {
    for (double& c : b) c = -c;
    dot = -dot;
  }
  double wa = 1 - u, wb = u;
  if (dot < 1 - 1e-9) {
    const double angle = std::acos(dot > 1 ? 1 : dot);
    const double sine = std::sin(angle);
    wa = std::sin((1 - u) * angle) / sine;
    wb = std::sin(u * angle) / sine;
  }
  double norm = 0;
  for (int i = 0; i < 4; ++i) {
    out[i] = wa * a[i] + wb * b[i];
    norm += out[i] * out[i];
  }
  norm = std::sqrt(norm);
  if (norm > 0) {
    for (int i = 0; i < 4; ++i) out[i] /= norm;
  }
}

template <typename Key>
Status CheckTimes(const Key* keys, unsigned count, const std::string& what, const char* kind) {
  for (unsigned k = 0; k < count; ++k) {
    if (!std::isfinite(keys[k].mTime)) {
      return InvalidArgument(what + ": " + kind + " key " + std::to_string(k) +
                             " has a non-finite time");
    }
    if (k > 0 && keys[k].mTime < keys[k - 1].mTime) {
      return InvalidArgument(what + ": " + kind + " key times decrease at key " +
                             std::to_string(k));
    }
  }
  return OkStatus();
}

bool Finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Mat4 ToMat4(const aiMatrix4x4& m) {
  return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2,
          m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}

NodeTrs DecomposeNodeTransform(const aiNode& node) {
  aiVector3D scaling, position;
  aiQuaternion rotation;
  node.mTransformation.Decompose(scaling, rotation, position);
  NodeTrs trs;
  trs.t[0] = position.x, trs.t[1] = position.y, trs.t[2] = position.z;
  trs.r[0] = rotation.x, trs.r[1] = rotation.y, trs.r[2] = rotation.z, trs.r[3] = rotation.w;
  trs.s[0] = scaling.x, trs.s[1] = scaling.y, trs.s[2] = scaling.z;
  return trs;
}

Status CheckNodeChannel(const aiNodeAnim& channel, const std::string& what) {
  if (const Status s =
          CheckTimes(channel.mPositionKeys, channel.mNumPositionKeys, what, "position");
      !s.ok()) {
    return s;
  }
  if (const Status s =
          CheckTimes(channel.mRotationKeys, channel.mNumRotationKeys, what, "rotation");
      !s.ok()) {
    return s;
  }
  if (const Status s = CheckTimes(channel.mScalingKeys, channel.mNumScalingKeys, what, "scaling");
      !s.ok()) {
    return s;
  }
  for (unsigned k = 0; k < channel.mNumPositionKeys; ++k) {
    if (!Finite(channel.mPositionKeys[k].mValue)) {
      return InvalidArgument(what + ": position key " + std::to_string(k) + " is not finite");
    }
  }
  for (unsigned k = 0; k < channel.mNumScalingKeys; ++k) {
    if (!Finite(channel.mScalingKeys[k].mValue)) {
      return InvalidArgument(what + ": scaling key " + std::to_string(k) + " is not finite");
    }
  }
  for (unsigned k = 0; k < channel.mNumRotationKeys; ++k) {
    const aiQuaternion& q = channel.mRotationKeys[k].mValue;
    const double norm =
        double{q.x} * q.x + double{q.y} * q.y + double{q.z} * q.z + double{q.w} * q.w;
    if (!std::isfinite(norm) || norm == 0) {
      return InvalidArgument(what + ": rotation key " + std::to_string(k) +
                             " is not a finite nonzero quaternion");
    }
  }
  return OkStatus();
}

Status CheckMorphChannel(const aiMeshMorphAnim& channel, unsigned num_targets,
                         const std::string& what) {
  DDC_RETURN_IF_ERROR(CheckTimes(channel.mKeys, channel.mNumKeys, what, "morph"));
  for (unsigned k = 0; k < channel.mNumKeys; ++k) {
    const aiMeshMorphKey& key = channel.mKeys[k];
    for (unsigned i = 0; i < key.mNumValuesAndWeights; ++i) {
      if (key.mValues[i] >= num_targets) {
        return InvalidArgument(what + ": morph key " + std::to_string(k) + " names target " +
                               std::to_string(key.mValues[i]) + " of " +
                               std::to_string(num_targets));
      }
      if (!std::isfinite(key.mWeights[i])) {
        return InvalidArgument(what + ": morph key " + std::to_string(k) +
                               " has a non-finite weight");
      }
    }
  }
  return OkStatus();
}

void EvaluateNodeChannel(const aiNodeAnim& channel, double ticks, NodeTrs* trs) {
  if (channel.mNumPositionKeys > 0) {
    LerpVector(channel.mPositionKeys, channel.mNumPositionKeys, ticks, trs->t);
  }
  if (channel.mNumRotationKeys > 0) {
    SlerpQuaternion(channel.mRotationKeys, channel.mNumRotationKeys, ticks, trs->r);
  }
  if (channel.mNumScalingKeys > 0) {
    LerpVector(channel.mScalingKeys, channel.mNumScalingKeys, ticks, trs->s);
  }
}

void EvaluateMorphChannel(const aiMeshMorphAnim& channel, double ticks,
                          std::vector<double>* weights) {
  for (double& w : *weights) w = 0;
  if (channel.mNumKeys == 0) return;
  unsigned lo, hi;
  double u;
  Bracket(channel.mKeys, channel.mNumKeys, ticks, &lo, &hi, &u);
  const auto add = [weights](const aiMeshMorphKey& key, double factor) {
    for (unsigned i = 0; i < key.mNumValuesAndWeights; ++i) {
      (*weights)[key.mValues[i]] += factor * key.mWeights[i];
    }
  };
  add(channel.mKeys[lo], 1 - u);
  if (u > 0) add(channel.mKeys[hi], u);
}

}  // namespace ddc::mesh
