// SPDX-License-Identifier: Apache-2.0
// glTF animation samplers (glTF 2.0 section 3.11 and Appendix C): LINEAR (slerp for
// rotations), STEP and CUBICSPLINE (Hermite with in/out tangents scaled by the key interval).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "base/status_builders.h"
#include "mesh/gltf_internal.h"

namespace ddc::mesh {
namespace {

void NormalizeQuaternion(double* q) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm > 0) {
    for (int i = 0; i < 4; ++i) q[i] /= norm;
  }
}

// Shortest-path spherical interpolation between unit quaternions a and b.
void Slerp(const float* a, const float* b, double s, double* out) {
  double dot = 0;
  for (int i = 0; i < 4; ++i) dot += double{a[i]} * b[i];
  const double sign = dot < 0 ? -1.0 : 1.0;
  dot = std::min(1.0, std::fabs(dot));
  double wa = 1 - s, wb = s;
  if (dot < 1 - 1e-12) {
    const double angle = std::acos(dot);
    wa = std::sin((1 - s) * angle) / std::sin(angle);
    wb = std::sin(s * angle) / std::sin(angle);
  }
  for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * sign * b[i];
  NormalizeQuaternion(out);
}

}  // namespace

Result<Sampler> ReadSampler(const tinygltf::Model& model, const tinygltf::AnimationSampler& s,
                            int width, bool quaternion, const std::string& what) {
  Sampler sampler;
  sampler.width = width;
  sampler.quaternion = quaternion;
  if (s.interpolation == "STEP") {
    sampler.interpolation = Sampler::Interpolation::kStep;
  } else if (s.interpolation == "CUBICSPLINE") {
    sampler.interpolation = Sampler::Interpolation::kCubic;
  } else if (s.interpolation.empty() || s.interpolation == "LINEAR") {
    sampler.interpolation = Sampler::Interpolation::kLinear;
  } else {
    return InvalidArgument(what + ": unknown interpolation '" + s.interpolation + "'");
  }
  Result<std::vector<float>> times = ReadFloatAccessor(model, s.input, what + " input");
  if (!times.ok()) return times.status();
  Result<std::vector<float>> values = ReadFloatAccessor(model, s.output, what + " output");
  if (!values.ok()) return values.status();
  sampler.times = std::move(times.value());
  sampler.values = std::move(values.value());
  const size_t keys = sampler.times.size();
  const size_t per_key =
      size_t(width) * (sampler.interpolation == Sampler::Interpolation::kCubic ? 3 : 1);
  if (keys == 0 || sampler.values.size() != keys * per_key) {
    return InvalidArgument(what + ": " + std::to_string(keys) + " keys but " +
                           std::to_string(sampler.values.size()) + " output values (expected " +
                           std::to_string(keys * per_key) + ")");
  }
  for (size_t k = 0; k < keys; ++k) {
    if (!std::isfinite(sampler.times[k]) || (k > 0 && sampler.times[k] <= sampler.times[k - 1])) {
      return InvalidArgument(what + ": key times are not finite and strictly increasing");
    }
  }
  return sampler;
}

void EvaluateSampler(const Sampler& sampler, double t, double* out) {
  const int w = sampler.width;
  const bool cubic = sampler.interpolation == Sampler::Interpolation::kCubic;
  const size_t stride = size_t(w) * (cubic ? 3 : 1);
  // A key's value: the middle third of a CUBICSPLINE key.
  auto value = [&](size_t k) { return sampler.values.data() + k * stride + (cubic ? w : 0); };
  const std::vector<float>& times = sampler.times;
  const size_t last = times.size() - 1;
  size_t k = 0;
  if (t <= times.front() || last == 0) {
    k = 0;
  } else if (t >= times[last]) {
    k = last;
  } else {
    k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  }
  if (t <= times.front() || t >= times[last] || last == 0 ||
      sampler.interpolation == Sampler::Interpolation::kStep) {
    const float* v = value(k);
    for (int i = 0; i < w; ++i) out[i] = v[i];
    if (sampler.quaternion) NormalizeQuaternion(out);
    return;
  }
  const double t0 = times[k], t1 = times[k + 1], td = t1 - t0;
  const double s = (t - t0) / td;
  if (!cubic) {
    if (sampler.quaternion) {
      Slerp(value(k), value(k + 1), s, out);
      return;
    }
    for (int i = 0; i < w; ++i) out[i] = (1 - s) * value(k)[i] + s * value(k + 1)[i];
    return;
  }
  const float* out_tangent = sampler.values.data() + k * stride + 2 * w;  // b_k
  const float* in_tangent = sampler.values.data() + (k + 1) * stride;     // a_{k+1}
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  for (int i = 0; i < w; ++i) {
    out[i] = h00 * value(k)[i] + h10 * td * out_tangent[i] + h01 * value(k + 1)[i] +
             h11 * td * in_tangent[i];
  }
  if (sampler.quaternion) NormalizeQuaternion(out);
}

}  // namespace ddc::mesh
