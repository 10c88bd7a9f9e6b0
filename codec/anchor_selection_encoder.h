// SPDX-License-Identifier: Apache-2.0
// Choice of anchor vertices, whose PCA coefficients are sent directly (encoder only: the
// decoder receives the indices).
#ifndef DDC_CODEC_ANCHOR_SELECTION_ENCODER_H_
#define DDC_CODEC_ANCHOR_SELECTION_ENCODER_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace ddc::codec {

// Returns max(requested, num_components) distinct vertex indices, sorted ascending.
// First one anchor per connected component — the Laplacian's null space holds one constant
// per component, so a component without an anchor is undetermined (chickenCrossing has 41
// components; codec/README.md, "Parameters") — the vertex nearest its component's centroid; then
// farthest-point sampling (Euclidean, on `positions`, V x 3) from the anchors chosen so far. Ties
// go to the lowest index, so the choice is deterministic. component_of_vertex: V entries in [0,
// num_components). requested is capped at V.
std::vector<uint32_t> SelectAnchors(const Eigen::MatrixXd& positions,
                                    const std::vector<uint32_t>& component_of_vertex,
                                    uint32_t num_components, uint32_t requested);

}  // namespace ddc::codec

#endif  // DDC_CODEC_ANCHOR_SELECTION_ENCODER_H_
