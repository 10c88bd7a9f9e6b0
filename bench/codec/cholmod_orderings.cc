// SPDX-License-Identifier: Apache-2.0
// What CHOLMOD does with a stream's normal equations N = L̃ᵀL̃, and what other choices would
// cost: for each configuration (ordering, simplicial / supernodal, postorder) the analysis,
// factorization and r-column solve times, nnz(L), the flop count and what CHOLMOD selected.
// Calls CHOLMOD directly (the library hides it), on the matrix the decoder factors.
//   cholmod_orderings anim.ddm [--repeat 3] [--threads 2] [--only metis --only main ...]
#include <suitesparse/cholmod.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "codec/anchored_solver_shared.h"
#include "codec/stream_decoder.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Config {
  const char* name;
  int supernodal;  // CHOLMOD_SIMPLICIAL, CHOLMOD_AUTO or CHOLMOD_SUPERNODAL
  double sn_switch;
  int nmethods;  // 0: CHOLMOD's default strategy (AMD, METIS when AMD fills badly)
  int ordering;  // method[0].ordering when nmethods == 1
  int postorder;
};

const char* OrderingName(int ordering) {
  switch (ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_AMD:
      return "amd";
    case CHOLMOD_METIS:
      return "metis";
    case CHOLMOD_NESDIS:
      return "nesdis";
    case CHOLMOD_COLAMD:
      return "colamd";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_POSTORDERED:
      return "postordered";
    default:
      return "?";
  }
}

cholmod_sparse LowerView(const Eigen::SparseMatrix<double>& lower) {
  cholmod_sparse a{};
  a.nrow = a.ncol = static_cast<size_t>(lower.rows());
  a.nzmax = static_cast<size_t>(lower.nonZeros());
  a.p = const_cast<int*>(lower.outerIndexPtr());
  a.i = const_cast<int*>(lower.innerIndexPtr());
  a.x = const_cast<double*>(lower.valuePtr());
  a.stype = -1;
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  return a;
}

// Solves the columns [c0, c1) of rhs with its own cholmod_common (the factor is only read).
void SolveColumns(cholmod_factor* factor, const Eigen::MatrixXd& rhs, Eigen::Index c0,
                  Eigen::Index c1, Eigen::MatrixXd* x) {
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(rhs.rows());
  b.ncol = static_cast<size_t>(c1 - c0);
  b.nzmax = b.nrow * b.ncol;
  b.d = b.nrow;
  b.x = const_cast<double*>(rhs.data() + c0 * rhs.rows());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* sol = cholmod_solve(CHOLMOD_A, factor, &b, &c);
  if (sol != nullptr) {
    x->middleCols(c0, c1 - c0) =
        Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(sol->x), rhs.rows(), c1 - c0);
    cholmod_free_dense(&sol, &c);
  }
  cholmod_finish(&c);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"CHOLMOD's choices on one .ddm stream's normal equations"};
  std::string path;
  unsigned repeat = 3;
  unsigned threads = 2;
  bool big_only = false;
  std::vector<std::string> only;
  app.add_option("stream", path, ".ddm file")->required();
  app.add_option("--repeat", repeat, "runs; the minimum is printed")->capture_default_str();
  app.add_option("--threads", threads, "threads of the last solve column")->capture_default_str();
  app.add_flag("--skip-simplicial-metis", big_only, "skip the slow simplicial nested dissection");
  app.add_option("--only", only, "run only the configurations whose name contains one of these");
  CLI11_PARSE(app, argc, argv);
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  const auto symbols = ddc::codec::DecodeSymbols(bytes.data(), bytes.size(), ddc::DecoderLimits());
  if (!symbols.ok()) {
    std::fprintf(stderr, "%s\n", symbols.status().ToString().c_str());
    return 3;
  }
  const auto L = ddc::codec::DecodedLaplacian(symbols.value());
  if (!L.ok()) return 3;
  const auto normal = ddc::codec::AnchoredNormalMatrix(L.value(), symbols.value().anchors.indices,
                                                       symbols.value().parameters.anchor_weight);
  if (!normal.ok()) return 3;
  const Eigen::SparseMatrix<double>& N = normal.value();
  const Eigen::Index r = symbols.value().deltas.cols();
  // Any right-hand side of the real shape times the same; the decoder's own is L̃ᵀD̃.
  const Eigen::MatrixXd rhs = L.value().transpose() * (symbols.value().deltas.cast<double>() *
                                                       symbols.value().parameters.delta_step);
  std::printf("V %lld  nnz(tril N) %lld  r %lld\n", static_cast<long long>(N.rows()),
              static_cast<long long>(N.nonZeros()), static_cast<long long>(r));
  std::vector<Config> configs = {
      {"main: auto/300 default", CHOLMOD_AUTO, 300.0, 0, CHOLMOD_AMD, 1},
      {"simplicial amd", CHOLMOD_SIMPLICIAL, 0.0, 1, CHOLMOD_AMD, 1},
      {"simplicial metis", CHOLMOD_SIMPLICIAL, 0.0, 1, CHOLMOD_METIS, 1},
      {"simplicial nesdis", CHOLMOD_SIMPLICIAL, 0.0, 1, CHOLMOD_NESDIS, 1},
      {"supernodal amd", CHOLMOD_SUPERNODAL, 0.0, 1, CHOLMOD_AMD, 1},
      {"supernodal metis", CHOLMOD_SUPERNODAL, 0.0, 1, CHOLMOD_METIS, 1},
      {"supernodal nesdis", CHOLMOD_SUPERNODAL, 0.0, 1, CHOLMOD_NESDIS, 1},
      {"supernodal amd nopost", CHOLMOD_SUPERNODAL, 0.0, 1, CHOLMOD_AMD, 0},
      {"auto/40 default", CHOLMOD_AUTO, 40.0, 0, CHOLMOD_AMD, 1},
  };
  std::printf("%-24s %8s %8s %8s %8s %8s %12s %12s %6s %s\n", "config", "analyze", "factor",
              "solve", "solve_T", "total", "nnz(L)", "flops", "super", "ordering");
  cholmod_sparse a = LowerView(N);
  for (const Config& config : configs) {
    if (big_only && config.supernodal == CHOLMOD_SIMPLICIAL && config.ordering != CHOLMOD_AMD) {
      continue;
    }
    if (!only.empty() && std::none_of(only.begin(), only.end(), [&](const std::string& word) {
          return std::string(config.name).find(word) != std::string::npos;
        })) {
      continue;
    }
    double best_analyze = 1e30, best_factor = 1e30, best_solve = 1e30, best_threaded = 1e30;
    double lnz = 0, fl = 0;
    int is_super = 0, ordering = -1;
    for (unsigned k = 0; k < std::max(1u, repeat); ++k) {
      cholmod_common c;
      cholmod_start(&c);
      c.print = 0;
      c.supernodal = config.supernodal;
      if (config.sn_switch > 0) c.supernodal_switch = config.sn_switch;
      c.final_ll = 1;
      c.postorder = config.postorder;
      if (config.nmethods > 0) {
        c.nmethods = config.nmethods;
        c.method[0].ordering = config.ordering;
      }
      auto start = Clock::now();
      cholmod_factor* f = cholmod_analyze(&a, &c);
      best_analyze = std::min(best_analyze, Seconds(start));
      start = Clock::now();
      cholmod_factorize(&a, f, &c);
      best_factor = std::min(best_factor, Seconds(start));
      lnz = c.lnz;
      fl = c.fl;
      is_super = f->is_super;
      ordering = f->ordering;
      Eigen::MatrixXd x(rhs.rows(), rhs.cols());
      start = Clock::now();
      SolveColumns(f, rhs, 0, r, &x);
      best_solve = std::min(best_solve, Seconds(start));
      start = Clock::now();
      std::vector<std::thread> pool;
      for (unsigned t = 0; t < threads; ++t) {
        const Eigen::Index c0 = r * t / threads, c1 = r * (t + 1) / threads;
        if (c1 > c0) pool.emplace_back(SolveColumns, f, std::cref(rhs), c0, c1, &x);
      }
      for (std::thread& t : pool) t.join();
      best_threaded = std::min(best_threaded, Seconds(start));
      cholmod_free_factor(&f, &c);
      cholmod_finish(&c);
    }
    std::printf("%-24s %8.4f %8.4f %8.4f %8.4f %8.4f %12.0f %12.3g %6d %s\n", config.name,
                best_analyze, best_factor, best_solve, best_threaded,
                best_analyze + best_factor + best_solve, lnz, fl, is_super, OrderingName(ordering));
  }
  return 0;
}
