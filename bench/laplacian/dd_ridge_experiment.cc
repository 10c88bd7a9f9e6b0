// SPDX-License-Identifier: Apache-2.0
// The pipeline model's finding 3 (bench/RESULTS.md, "The pipeline model") checked: the DD fit
// on real PCA coefficients for several ridge values, with weight statistics and a decoder
// proxy (quantized delta, anchored normal equations).
//
// Usage: dd_ridge_experiment [sequence ...]   (default: samba horse-gallop pdance)
// Sequences are read from $DDC_SEQUENCES/<name> (default /tmp/ddc-data, where the shared
// sequences' archives are to be unpacked). Prints a Markdown table per sequence.
//
// Decoder proxy, per operator L (V x V): delta = L C (C: V x r PCA coefficients), uniform
// quantization with step q = 0.0015 x first-frame bounding-box diagonal, then
// N C' = L^T delta_q + E_a^T C_a with N = L^T L + E_a^T E_a (~200 anchors: one per
// component, then evenly spaced, weight 1, exact anchor values). "KG" =
// 100 |X - X'|_F / |X - frame centroids|_F including the PCA truncation; "rate" = ideal
// order-0 entropy of the quantized delta, per column, in bits per frame and vertex.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/laplacian/sequence.h"
#include "laplacian/dd_fit.h"
#include "laplacian/operators.h"
#include "laplacian/properties.h"
#include "laplacian/sparse_solver.h"

namespace ddc::laplacian::bench {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<uint32_t> Anchors(const MeshTopology& topo, uint32_t count) {
  std::vector<uint32_t> anchors = topo.component_representatives();
  const uint32_t V = topo.num_vertices();
  for (uint32_t k = 0; anchors.size() < count && k < count; ++k) {
    const uint32_t v = static_cast<uint32_t>((uint64_t{k} * V + V / 2) / count) % V;
    if (std::find(anchors.begin(), anchors.end(), v) == anchors.end()) anchors.push_back(v);
  }
  return anchors;
}

struct Row {
  std::string name;
  double fit_seconds = 0.0;
  double ridge_used = -1.0;
  double wmin = 0.0, wmax = 0.0, negative = -1.0;
  double residual = 0.0;
  double kg = 0.0, rate = 0.0, amplification = 0.0, condition = 0.0;
};

void Evaluate(const SpMat& L, const MeshTopology& topo, const Pca& pca, double step,
              const std::vector<uint32_t>& anchors, int frames, Row* row) {
  const Eigen::MatrixXd& C = pca.coefficients;
  const Eigen::MatrixXd delta = L * C;
  Eigen::MatrixXd q = (delta / step).array().round();
  // Ideal order-0 entropy per column.
  double bits = 0.0;
  for (Eigen::Index c = 0; c < q.cols(); ++c) {
    std::map<long long, int> hist;
    for (Eigen::Index i = 0; i < q.rows(); ++i) ++hist[static_cast<long long>(q(i, c))];
    for (const auto& [symbol, n] : hist) {
      const double p = static_cast<double>(n) / q.rows();
      bits -= n * std::log2(p);
    }
  }
  row->rate = bits / (static_cast<double>(topo.num_vertices()) * frames);
  const SpMat N = NormalMatrix(L, anchors, 1.0).value();
  Eigen::MatrixXd rhs = SpMat(L.transpose()) * (q * step);
  for (uint32_t a : anchors) rhs.row(a) += C.row(a);
  const SparseSpdSolver solver = SparseSpdSolver::Factor(N).value();
  Eigen::MatrixXd decoded;
  if (!solver.Solve(rhs, &decoded).ok()) return;
  const double err2 = (C - decoded).squaredNorm() + pca.truncation_error * pca.truncation_error;
  row->kg = 100.0 * std::sqrt(err2) / pca.centered.norm();
  row->amplification = NormalMatrixPerturbation(N, 1e-6, 7).value().amplification;
  const Result<ConditionEstimate> cond = EstimateCondition(N);
  row->condition = cond.ok() ? cond.value().condition : -1.0;
}

void WeightStats(const std::vector<double>& w, Row* row) {
  row->wmin = *std::min_element(w.begin(), w.end());
  row->wmax = *std::max_element(w.begin(), w.end());
  row->negative = 100.0 * std::count_if(w.begin(), w.end(), [](double x) { return x < 0.0; }) /
                  static_cast<double>(w.size());
}

int Run(const std::string& name, int r) {
  const std::optional<Sequence> seq = ReadSequence(SequencesRoot() + "/" + name, name);
  if (!seq) {
    std::printf("%s: not found under %s (unpack ../shared/datasets first)\n", name.c_str(),
                SequencesRoot().c_str());
    return 1;
  }
  const MeshTopology topo = MeshTopology::Build(seq->num_vertices, seq->triangles).value();
  const int F = static_cast<int>(seq->frames.size());
  const Pca pca = TrajectoryPca(*seq, r);
  const double step = 0.0015 * FirstFrameDiagonal(*seq);
  const std::vector<uint32_t> anchors = Anchors(topo, 200);
  std::printf(
      "\n### %s: V = %u, F = %d, E = %u, components = %u, r = %ld, %zu anchors, "
      "step = 0.0015 x diagonal, PCA floor KG = %.3f %%\n\n",
      name.c_str(), seq->num_vertices, F, topo.num_edges(), topo.num_components(),
      static_cast<long>(pca.coefficients.cols()), anchors.size(),
      100.0 * pca.truncation_error / pca.centered.norm());
  std::printf(
      "| operator | ridge used | fit s | w min | w max | %% negative | rel. residual | "
      "rate bpfv | KG %% | Δ amplification | cond(N) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Row> rows;
  Eigen::MatrixXd average = Eigen::MatrixXd::Zero(seq->num_vertices, 3);
  for (const auto& f : seq->frames) average += f / F;
  {
    Row row;
    row.name = "mean value (avg frame)";
    const SpMat L = BuildLaplacian(LaplacianKind::kMeanValue, topo, average).value();
    row.residual = std::sqrt(DdDataResidual(L, pca.coefficients)) /
                   (pca.coefficients.rowwise() - pca.coefficients.colwise().mean()).norm();
    WeightStats(SlotWeights(topo, L).value(), &row);
    Evaluate(L, topo, pca, step, anchors, F, &row);
    rows.push_back(row);
  }
  {
    Row row;
    row.name = "tutte";
    const SpMat L = BuildCombinatorialLaplacian(LaplacianKind::kTutte, topo).value();
    row.residual = std::sqrt(DdDataResidual(L, pca.coefficients)) /
                   (pca.coefficients.rowwise() - pca.coefficients.colwise().mean()).norm();
    WeightStats(SlotWeights(topo, L).value(), &row);
    Evaluate(L, topo, pca, step, anchors, F, &row);
    rows.push_back(row);
  }
  for (double ridge : {0.0, 1e-6, 1e-5, 1e-4, 1e-3}) {
    Row row;
    char label[64];
    std::snprintf(label, sizeof label, "dd ridge %g", ridge);
    row.name = label;
    DdFitOptions options;
    options.ridge = ridge;
    const auto start = std::chrono::steady_clock::now();
    const Result<DdFit> fit = FitSymmetricDd(topo, pca.coefficients, options);
    row.fit_seconds = Seconds(start);
    if (!fit.ok()) {
      std::printf("| %s | fit failed: %s |\n", label, fit.status().ToString().c_str());
      continue;
    }
    row.ridge_used = fit.value().ridge_used;
    row.residual = fit.value().relative_residual;
    WeightStats(fit.value().edge_weights, &row);
    Evaluate(fit.value().laplacian, topo, pca, step, anchors, F, &row);
    rows.push_back(row);
  }
  for (double ridge : {0.0, 1e-4}) {
    Row row;
    char label[64];
    std::snprintf(label, sizeof label, "dd-asym ridge %g", ridge);
    row.name = label;
    DdFitOptions options;
    options.ridge = ridge;
    const auto start = std::chrono::steady_clock::now();
    const DdAsymmetricFit fit = FitAsymmetricDd(topo, pca.coefficients, options).value();
    row.fit_seconds = Seconds(start);
    row.ridge_used = ridge;
    row.residual = fit.relative_residual;
    WeightStats(fit.slot_weights, &row);
    Evaluate(fit.laplacian, topo, pca, step, anchors, F, &row);
    rows.push_back(row);
  }
  for (const Row& row : rows) {
    std::printf("| %s | %s | %.3f | %.3f | %.3f | %.1f | %.4f | %.3f | %.3f | %.3g | %.3g |\n",
                row.name.c_str(), row.ridge_used < 0 ? "-" : Format(row.ridge_used).c_str(),
                row.fit_seconds, row.wmin, row.wmax, row.negative, row.residual, row.rate, row.kg,
                row.amplification, row.condition);
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace
}  // namespace ddc::laplacian::bench

int main(int argc, char** argv) {
  std::vector<std::string> names;
  for (int i = 1; i < argc; ++i) names.emplace_back(argv[i]);
  if (names.empty()) names = {"samba", "horse-gallop", "pdance"};
  int failures = 0;
  for (const std::string& name : names) failures += ddc::laplacian::bench::Run(name, 55);
  return failures == 0 ? 0 : 1;
}
