// SPDX-License-Identifier: Apache-2.0
// Report for bench/RESULTS.md: streaming accuracy against the exact PCA, streaming time and peak
// memory (each configuration in a child process, peak RSS from wait4's rusage), and the basis
// rate with and without temporal prediction.
// Usage: pca_report [accuracy|memory|rate|all]   (DDC_DATA_DIR: unpacked sequences, default
// /tmp/ddc-data). Internal: pca_report --child MODE.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/pca/bench_data.h"
#include "bitstream/byte_io.h"
#include "pca/basis_decoder.h"
#include "pca/basis_encoder.h"
#include "pca/streaming_pca.h"
#include "pca/trajectory_layout.h"
#include "pca/trajectory_pca.h"

namespace ddc::pca {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <typename T>
T OrDie(Result<T> r, const char* what) {
  if (!r.ok()) {
    std::fprintf(stderr, "%s: %s\n", what, r.status().ToString().c_str());
    std::exit(1);
  }
  return std::move(r).value();
}

// Frames read from their OBJ files on every request (ddc::ReadMeshFile): nothing but one frame
// is held.
class ObjFileFrameSource final : public FrameSource {
 public:
  explicit ObjFileFrameSource(const std::string& dir) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".obj") files_.push_back(entry.path().string());
    }
    std::sort(files_.begin(), files_.end(), NaturalLess);
    num_vertices_ = OrDie(ReadMeshFile(files_.at(0)), "read").animation.num_vertices;
  }
  uint32_t num_vertices() const override { return num_vertices_; }
  uint32_t num_frames() const override { return static_cast<uint32_t>(files_.size()); }
  Status ReadFrame(uint32_t f, float* out) override {
    Result<AnimationReadResult> r = ReadMeshFile(files_[f]);
    if (!r.ok()) return r.status();
    const AnimatedMesh& frame = r.value().animation;
    if (frame.num_vertices != num_vertices_) {
      return Status(StatusCode::kInvalidArgument, "vertex count differs in " + files_[f]);
    }
    std::memcpy(out, frame.positions.data(), frame.positions.size() * sizeof(float));
    return OkStatus();
  }

 private:
  std::vector<std::string> files_;
  uint32_t num_vertices_ = 0;
};

double RetainedEnergy(const PcaResult& p) { return p.coefficients.squaredNorm(); }

void Accuracy() {
  const AnimatedMesh a = OrDie(bench::ReadSequence("samba"), "samba");
  const Eigen::MatrixXd t = OrDie(BuildTrajectoryMatrix(a), "trajectories");
  PcaOptions exact_options;
  exact_options.rank = RankChoice::Explicit(55);
  const PcaResult exact = OrDie(ComputePca(t, exact_options), "exact");
  const double exact_retained = RetainedEnergy(exact);
  std::printf("## streaming accuracy, samba r=55 (exact: retained %.7f, KG %.4f %%)\n",
              exact_retained / exact.total_energy,
              KgError(t, ReconstructTrajectories(exact.mean, exact.basis, exact.coefficients)));
  std::printf(
      "| q | p | passes | time s | retained (exact - streaming)/exact | residual ratio | KG %% "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int q : {0, 1, 2}) {
    for (int p : {5, 10, 20}) {
      StreamingPcaOptions options;
      options.rank = RankChoice::Explicit(55);
      options.power_iterations = q;
      options.oversampling = p;
      StreamingPcaStats stats;
      AnimatedMeshFrameSource source(a);
      const double t0 = Now();
      const PcaResult s = OrDie(ComputeStreamingPca(source, options, &stats), "streaming");
      const double seconds = Now() - t0;
      const double retained = RetainedEnergy(s);
      std::printf("| %d | %d | %d | %.3f | %.2e | %.4f | %.4f |\n", q, p, stats.passes, seconds,
                  (exact_retained - retained) / exact_retained,
                  (s.total_energy - retained) / (exact.total_energy - exact_retained),
                  KgError(t, ReconstructTrajectories(s.mean, s.basis, s.coefficients)));
    }
  }
}

// Runs in a child process; prints "seconds" and lets the parent read the peak RSS.
int Child(const std::string& mode) {
  const std::string dir = bench::DataDir() + "/samba";
  const double t0 = Now();
  if (mode == "baseline") {
    ObjFileFrameSource source(dir);
    std::vector<float> frame(size_t{source.num_vertices()} * 3);
    if (!source.ReadFrame(0, frame.data()).ok()) return 1;
  } else if (mode == "stream-disk" || mode == "stream-disk-basis-only") {
    ObjFileFrameSource source(dir);
    StreamingPcaOptions options;
    options.rank = RankChoice::Explicit(55);
    options.compute_coefficients = mode == "stream-disk";
    StreamingPcaStats stats;
    OrDie(ComputeStreamingPca(source, options, &stats), "streaming");
  } else if (mode == "exact-disk") {
    const AnimatedMesh a = OrDie(bench::ReadSequence("samba"), "samba");
    const Eigen::MatrixXd t = OrDie(BuildTrajectoryMatrix(a), "trajectories");
    PcaOptions options;
    options.rank = RankChoice::Explicit(55);
    OrDie(ComputePca(t, options), "exact");
  } else {
    return 2;
  }
  std::printf("%.3f\n", Now() - t0);
  return 0;
}

void Memory(const char* self) {
  std::printf("## samba r=55 from OBJ files on disk: time and peak RSS (child processes)\n");
  std::printf("| mode | wall s | peak RSS MiB |\n|---|---|---|\n");
  for (const char* mode : {"baseline", "stream-disk-basis-only", "stream-disk", "exact-disk"}) {
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) return;
    const pid_t pid = fork();
    if (pid == 0) {
      dup2(pipe_fd[1], STDOUT_FILENO);
      close(pipe_fd[0]);
      execl(self, self, "--child", mode, static_cast<char*>(nullptr));
      _exit(127);
    }
    close(pipe_fd[1]);
    char buffer[64] = {0};
    const ssize_t n = read(pipe_fd[0], buffer, sizeof(buffer) - 1);
    close(pipe_fd[0]);
    int status = 0;
    struct rusage usage;
    wait4(pid, &status, 0, &usage);
    std::printf("| %s | %s | %.1f |\n", mode,
                n > 0 ? std::string(buffer, std::strcspn(buffer, "\n")).c_str() : "failed",
                usage.ru_maxrss / 1024.0);
  }
}

void Rate() {
  std::printf("## basis rate, r=55: bits per basis value (basis stream incl. order symbols)\n");
  std::printf(
      "| sequence | bits | none | first | second | chosen per vector | saving | orders n/1/2 | "
      "mean bytes | basis+mean bpfv |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"samba", "chickenCrossing"}) {
    const AnimatedMesh a = OrDie(bench::ReadSequence(name), name);
    const Eigen::MatrixXd t = OrDie(BuildTrajectoryMatrix(a), "trajectories");
    PcaOptions options;
    options.rank = RankChoice::Explicit(55);
    const PcaResult pca = OrDie(ComputePca(t, options), "exact");
    for (int bits : {12, 16, 18}) {
      const QuantizedBasis q =
          OrDie(QuantizeBasis(pca.mean, pca.basis, bits, DefaultMeanStep(t, a.num_frames)), "q");
      double bpv[4];
      BasisCodingStats best;
      int i = 0;
      for (PredictionChoice c : {PredictionChoice::kNone, PredictionChoice::kFirstOrder,
                                 PredictionChoice::kSecondOrder, PredictionChoice::kBest}) {
        bitstream::ByteWriter out;
        const BasisCodingStats s = OrDie(EncodeBasis(q, {c}, &out), "encode");
        bitstream::ByteReader in(out.data(), out.size());
        const QuantizedBasis d = OrDie(DecodeBasis(&in, q.layout), "decode");
        if (d.basis != q.basis || d.mean != q.mean || !in.AtEnd()) {
          std::fprintf(stderr, "round trip failed\n");
          std::exit(1);
        }
        bpv[i++] = s.BitsPerBasisValue(q.layout);
        if (c == PredictionChoice::kBest) best = s;
      }
      std::printf("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.1f %% | %d/%d/%d | %zu | %.4f |\n",
                  name, bits, bpv[0], bpv[1], bpv[2], bpv[3], 100.0 * (1.0 - bpv[3] / bpv[0]),
                  best.order_counts[0], best.order_counts[1], best.order_counts[2], best.mean_bytes,
                  8.0 * best.total_bytes() / (double(a.num_vertices) * a.num_frames));
    }
  }
}

}  // namespace
}  // namespace ddc::pca

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--child") return ddc::pca::Child(argv[2]);
  const std::string what = argc > 1 ? argv[1] : "all";
  if (what == "accuracy" || what == "all") ddc::pca::Accuracy();
  if (what == "memory" || what == "all") ddc::pca::Memory("/proc/self/exe");
  if (what == "rate" || what == "all") ddc::pca::Rate();
  return 0;
}
