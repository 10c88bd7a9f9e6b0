// SPDX-License-Identifier: Apache-2.0
// Laplacian mesh processing with any of the thesis's discrete Laplacians (J. Dvořák, "Data
// Dependent Laplacian for dynamic mesh compression", 2018, §3): mean curvature, smoothing
// (iterative, Taubin, implicit fairing, dynamic meshes), barycentric parameterization,
// Laplacian surface editing, δ-interpolation morphing and least-squares meshes.
// Definitions, sign conventions and design notes: processing/README.md.
//
// Common conventions.
// - Positions are double, num_vertices x 3 row-major: positions[3 * v + k]. Triangles are
//   3 vertex indices per face, 0-based, counter-clockwise seen from outside.
// - Operators follow the library's Laplacian convention: L is V x V, L(i, j) = w_ij for a
//   neighbour j of i, L(i, i) = -sum_j w_ij, delta = L x, so for unit-sum weights
//   delta_i = (weighted centroid of the ring) - x_i.
// - Weights and step sizes that the caller gives relative to "the operator's scale" are
//   multiplied by (steps: divided by) s = mean_i |L(i, i)|, which is 1 for the unit-sum
//   kinds (tutte, cotan, mean-value, dd, dd-asym) and e.g. ~6 for kirchhoff or ~1/h^2 for
//   cotan-area on a mesh of edge length h (thesis §6.2.2). So one parameter value means
//   roughly the same for every kind.
// - The DD kinds are fitted (exactly, with laplacian/dd_fit.h) on training data: by default
//   the data the operation works on (the mesh's own positions; all frames for an animation;
//   both meshes for a morph), or LaplacianOptions::dd_training_frames when given.
// Errors common to every function: kInvalidArgument when ValidateMesh fails or an option is
// out of its documented range (the message names it); kNumericalFailure when a linear system
// is singular (e.g. a DD operator that is not definite); kResourceExhausted when memory runs
// out. Safe on untrusted meshes (validated first; degenerate triangles give finite, if
// meaningless, results). Thread-safe: calls share no state.
#ifndef DDCODEC_PROCESSING_H_
#define DDCODEC_PROCESSING_H_

#include <cstdint>
#include <string>
#include <vector>

#include "ddcodec/animation.h"
#include "ddcodec/export.h"
#include "ddcodec/laplacian_kind.h"
#include "ddcodec/status.h"

namespace ddc {

// The kinds processing accepts (LaplacianOptions::kind): every LaplacianKind except the
// stream kinds mv-average and cotan-average, which name the codec's choice of frame (use
// mean-value or cotan). Every function fails with kInvalidArgument, listing these names, for
// any other value.
DDC_EXPORT bool IsProcessingLaplacian(LaplacianKind kind);

// A static triangle mesh (one frame).
struct TriangleMesh {
  uint32_t num_vertices = 0;
  std::vector<uint32_t> triangles;  // 3 per face
  std::vector<double> positions;    // num_vertices x 3

  size_t num_triangles() const { return triangles.size() / 3; }
};

// At least 3 vertices and one triangle, positions.size() == 3 * num_vertices, every index
// in range, every coordinate finite, at most 2^28 vertices and faces. kInvalidArgument
// names the first violation.
DDC_EXPORT Status ValidateMesh(const TriangleMesh& mesh);
// Frame f of an animation (float -> double). Precondition: f < animation.num_frames and
// the animation's sizes agree (ValidateAnimation).
DDC_EXPORT TriangleMesh MeshFromFrame(const AnimatedMesh& animation, uint32_t f);
// A one-frame animation of the mesh (double -> float, rounded to nearest).
DDC_EXPORT AnimatedMesh AnimationFromMesh(const TriangleMesh& mesh);

struct LaplacianOptions {
  LaplacianKind kind = LaplacianKind::kCotan;
  // Ridge rho of the DD fit toward 1/deg weights (laplacian/dd_fit.h; the library's
  // recommended 1e-4 by default, 0 = the thesis's unregularized DD). >= 0.
  double dd_ridge = 1e-4;
  // DD training data replacing the default (see the file comment): n >= 1 frames of the
  // same mesh, frame-major n x V x 3 (stacked as V x 3n columns for the fit). Empty = default.
  std::vector<double> dd_training_frames;
};

// ---------------------------------------------------------------------------------------
// Mean curvature (§3.1).
// Per-vertex signed mean curvature H_i (units 1 / length; H = 1/R on a sphere of radius R
// with outward-facing triangles; negative where the surface bends away from its normal):
//   H_i = sign(-delta_i . n_i) |delta_i| / (2 s_i),
// delta = L x, n_i the area-weighted vertex normal, and s_i the factor that turns the
// operator's delta into the Laplace-Beltrami operator's (-2 H n):
//   cotan-area: s_i = 1 (delta is already the area-normalized cotangent Laplacian);
//   every other kind: s_i = (sum_j w_ij) * mean_j |x_j - x_i|^2 / 4 (sum_j |w_ij| if the
//   sum is not positive), exact for every kind on a regular equilateral mesh.
// Boundary vertices get values too (not meaningful there); isolated vertices get 0.
// Returns num_vertices values.
DDC_EXPORT Result<std::vector<double>> EstimateMeanCurvature(const TriangleMesh& mesh,
                                                             const LaplacianOptions& laplacian);

// ---------------------------------------------------------------------------------------
// Smoothing (§3.2). One operator L, built on the input geometry, is used for every step.
// Names: "iterative", "taubin", "implicit". Append only.
enum class SmoothingMethod : int {
  kIterative = 0,  // x <- x + lambda' L x, `iterations` times
  kTaubin = 1,     // x <- x + lambda' L x; x <- x + mu' L x, `iterations` times (Taubin 1995)
  kImplicit = 2,   // (I - lambda' dt L) x' = x, `iterations` times (Desbrun et al. 1999)
};
DDC_EXPORT const char* SmoothingMethodName(SmoothingMethod method);
DDC_EXPORT Result<SmoothingMethod> ParseSmoothingMethod(const std::string& name);

struct SmoothingOptions {
  SmoothingMethod method = SmoothingMethod::kTaubin;
  LaplacianOptions laplacian = {LaplacianKind::kTutte, 1e-4, {}};
  // lambda' = lambda / s, mu' = mu / s with s = mean_i |L(i, i)| (file comment) when
  // rescale is true, else lambda' = lambda, mu' = mu.
  double lambda = 0.5;  // > 0 (explicit methods: <= 1 for stability with unit sums)
  double mu = -0.53;    // Taubin only: < 0, |mu| > lambda
  bool rescale = true;
  uint32_t iterations = 10;  // >= 1, <= 100000
  double time_step = 1.0;    // implicit only: dt > 0
};
// Errors: the common ones; the implicit system (I - lambda' dt L) is factored with the SPD
// solver for symmetric kinds (falling back to sparse LU when it is not positive definite)
// and with sparse LU for the asymmetric ones (not symmetric, so not SPD).
DDC_EXPORT Result<TriangleMesh> SmoothMesh(const TriangleMesh& mesh,
                                           const SmoothingOptions& options);

// Dynamic mesh smoothing (§3.2.5): every frame smoothed with one shared operator, built on
// frame 0's geometry for the geometric kinds and fitted on all frames for the DD kinds.
// Returns an animation with the same connectivity, frame count and frame names. Errors: the
// common ones, and kInvalidArgument when ValidateAnimation fails.
DDC_EXPORT Result<AnimatedMesh> SmoothAnimation(const AnimatedMesh& animation,
                                                const SmoothingOptions& options);

// ---------------------------------------------------------------------------------------
// Parameterization (§3.3): barycentric (Tutte-style) mapping of a disk-topology mesh.
// The boundary loop is placed on the unit circle by arc length, counter-clockwise in the
// order that keeps counter-clockwise faces counter-clockwise; every interior vertex i
// satisfies sum_j L(i, j) u_j = 0 (row i of L, a convex combination for positive unit-sum
// weights, so Tutte's theorem guarantees no fold-over for tutte and mean-value).
//
// Angle distortion (§6.2.3): over every corner c of every triangle, |a_c - a'_c| in radians
// between the 3D angle and the planar one; sum, max and mean (sum / (3 F)). A triangle is
// flipped when its planar signed area is <= 0.
struct AngleDistortion {
  double sum = 0.0;
  double max = 0.0;
  double mean = 0.0;
};
struct Parameterization {
  std::vector<double> uv;               // num_vertices x 2
  std::vector<uint32_t> boundary_loop;  // boundary vertices in circle order
  uint32_t flipped_triangles = 0;
  AngleDistortion angle_distortion;
};
// Errors: the common ones; kInvalidArgument when the mesh is not a topological disk (one
// connected component, no isolated vertex, one boundary loop, no non-manifold edge,
// V - E + F = 1; the message says which test failed). The interior system is solved with
// the SPD solver for symmetric kinds and sparse LU otherwise.
DDC_EXPORT Result<Parameterization> ParameterizeDisk(const TriangleMesh& mesh,
                                                     const LaplacianOptions& laplacian);
// The angle distortion and flip count of any planar embedding uv (num_vertices x 2).
DDC_EXPORT Result<Parameterization> MeasureParameterization(const TriangleMesh& mesh,
                                                            const std::vector<double>& uv);

// ---------------------------------------------------------------------------------------
// Laplacian surface editing (§3.4; Sorkine et al. 2004, without rotation estimation):
// delta = L x0 with L built on the input, then the new positions x minimize
//   |L x - delta|^2 + sum_{soft handles} (w_h s)^2 |x_i - h_i|^2
//                   + sum_{soft anchors} (w_a s)^2 |x_i - x0_i|^2
// with fixed vertices (and handles, when handle_weight = 0) held exactly; every other
// vertex is unconstrained. Solved by the normal equations (SPD solver).
struct EditOptions {
  LaplacianOptions laplacian;
  std::vector<uint32_t> handles;         // vertices moved to handle_positions
  std::vector<double> handle_positions;  // handles.size() x 3 targets
  double handle_weight = 0.0;            // 0 = hard constraints; > 0 = soft, relative to s
  std::vector<uint32_t> fixed;           // held at their input positions exactly
  std::vector<uint32_t> soft_anchors;    // pulled toward their input positions
  double soft_anchor_weight = 1.0;       // > 0, relative to s
};
// Errors: the common ones; kInvalidArgument when an index is out of range or appears twice
// (in one set or across sets), handle_positions has the wrong size or a non-finite value, or
// a connected component has no handle, fixed vertex or soft anchor (its position would be
// undetermined).
DDC_EXPORT Result<TriangleMesh> EditMesh(const TriangleMesh& mesh, const EditOptions& options);

// ---------------------------------------------------------------------------------------
// Morphing (§3.5; Alexa 2003, "Differential coordinates for local mesh morphing and
// deformation"). Source and target share the connectivity. With per-vertex t_i (all equal
// to t for a whole-mesh morph), row i of the operator is (1 - t_i) L0(i, :) + t_i L1(i, :),
// L0 and L1 built on source and target (the DD kinds: one operator fitted on both meshes'
// positions, V x 6), and the target coordinates are
//   linear:   delta_i(t) = (1 - t_i) delta0_i + t_i delta1_i;
//   rotation: delta0_i rotated about delta0_i x delta1_i by t_i times the angle between them
//             (Rodrigues' formula), its length interpolated linearly between |delta0_i| and
//             |delta1_i| (linear interpolation where either is ~0).
// Anchors hold (1 - t_a) x0_a + t_a x1_a softly with weight anchor_weight * s.
// At t = 0 (t = 1) the result is the source (target) up to rounding.
enum class DeltaInterpolation : int { kLinear = 0, kRotation = 1 };  // "linear", "rotation"
DDC_EXPORT const char* DeltaInterpolationName(DeltaInterpolation interpolation);
DDC_EXPORT Result<DeltaInterpolation> ParseDeltaInterpolation(const std::string& name);

struct MorphOptions {
  LaplacianOptions laplacian;
  DeltaInterpolation interpolation = DeltaInterpolation::kRotation;
  // Anchor vertices; empty = automatic: the smallest vertex of every connected component,
  // then farthest-point samples (Euclidean, on the source) up to num_anchors in total.
  std::vector<uint32_t> anchors;
  uint32_t num_anchors = 8;
  double anchor_weight = 1.0;  // > 0, relative to s
  // Partial morph: num_vertices values t_i in [0, 1] replacing the global t. Empty = t
  // everywhere.
  std::vector<double> vertex_t;
};
// t in [0, 1] (ignored when vertex_t is given). Errors: the common ones; kInvalidArgument
// when the meshes' vertex counts or triangle lists differ, t or a t_i is outside [0, 1], an
// anchor is out of range.
DDC_EXPORT Result<TriangleMesh> Morph(const TriangleMesh& source, const TriangleMesh& target,
                                      double t, const MorphOptions& options);

// ---------------------------------------------------------------------------------------
// Least-squares meshes (§3.6; Sorkine & Cohen-Or 2004): from the connectivity and a few
// control points, x minimizes |L x|^2 + sum_c (w_c s)^2 |x_c - p_c|^2. L is built on the
// reference mesh's geometry (tutte and kirchhoff use only its connectivity; the default).
struct LsMeshOptions {
  LaplacianOptions laplacian = {LaplacianKind::kTutte, 1e-4, {}};
  std::vector<uint32_t> controls;         // control vertices
  std::vector<double> control_positions;  // controls.size() x 3; empty = reference positions
  std::vector<double> control_weights;    // controls.size() values > 0; empty = all 1
};
// Errors: the common ones; kInvalidArgument for a control out of range or repeated, arrays
// of the wrong size, a weight <= 0, or a connected component without a control.
DDC_EXPORT Result<TriangleMesh> LeastSquaresMesh(const TriangleMesh& reference,
                                                 const LsMeshOptions& options);

// ---------------------------------------------------------------------------------------
// Shape difference between two embeddings of one connectivity (the thesis's angle and area
// differences, §6.2.5-6.2.6): over all corners |a_c - a'_c| in radians (mean and max) and
// over all triangles |A'_t - A_t| / A_t (mean, triangles with A_t > 0 only), plus the RMS
// vertex distance divided by a's bounding-box diagonal.
struct ShapeDifference {
  double mean_angle_difference = 0.0;
  double max_angle_difference = 0.0;
  double mean_relative_area_difference = 0.0;
  double rms_distance = 0.0;
};
// Errors: kInvalidArgument when a mesh is invalid or the connectivities differ.
DDC_EXPORT Result<ShapeDifference> CompareShapes(const TriangleMesh& a, const TriangleMesh& b);

// Farthest-point samples (Euclidean): the smallest vertex of each connected component first
// (so there are at least as many samples as components, even above `count`), then
// repeatedly the vertex farthest from all chosen ones (lowest index on ties) until `count`
// vertices, or every vertex used by a triangle, are chosen. Deterministic. Errors: the
// common ones.
DDC_EXPORT Result<std::vector<uint32_t>> FarthestPointSamples(const TriangleMesh& mesh,
                                                              uint32_t count);

}  // namespace ddc

#endif  // DDCODEC_PROCESSING_H_
