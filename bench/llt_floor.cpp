// The floor of ../shared/qp/ANCHORS.md, measured here: a fixed-size Eigen LLT factor + solve of every H of one size
// class in a .qp file (12×12 for 4 feet in stance, 9×9 for 3), no constraints at all. It calibrates our instruction
// counts against the anchors' (5 974 instructions for 12×12, 3 859 for 9×9 on their machine).
//
// Usage: bench_llt_floor FILE.qp N [REPS]   (N = 12 or 9; REPS default 100)
// Under valgrind --tool=callgrind --collect-atstart=no, total instructions / (REPS × problems) is the count per solve.
#include <steepwalk/qp/qp_file.hpp>

#include <Eigen/Cholesky>
#include <valgrind/callgrind.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

template <int N>
int run(const std::vector<steepwalk::qp::Problem>& all, int reps) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  std::vector<Mat> hs;
  std::vector<Vec> gs;
  for (const auto& p : all) {
    if (p.n() != N) continue;
    hs.emplace_back(p.H);
    gs.emplace_back(p.g);
  }
  if (hs.empty()) {
    std::fprintf(stderr, "no problem with n = %d\n", N);
    return 1;
  }
  const std::size_t count = hs.size() * static_cast<std::size_t>(reps);
  std::vector<long long> ns(count);
  Vec x = Vec::Zero();
  double sink = 0.0;
  std::size_t k = 0;
  // Instrumentation on, then collection on: under --collect-atstart=no only this loop is counted.
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  for (int r = 0; r < reps; ++r) {
    for (std::size_t i = 0; i < hs.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      Eigen::LLT<Mat> llt(hs[i]);
      x = llt.solve(-gs[i]);
      const auto t1 = std::chrono::steady_clock::now();
      sink += x(0);
      ns[k++] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    }
  }
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_STOP_INSTRUMENTATION;
  std::sort(ns.begin(), ns.end());
  std::printf("{\"n\":%d,\"solves\":%zu,\"median_ns\":%lld,\"p99_ns\":%lld,\"checksum\":%.6e}\n", N, count,
              ns[count / 2], ns[std::min(count - 1, count * 99 / 100)], sink);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s FILE.qp N [REPS]   (N = 12 or 9)\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[2]);
  const int reps = argc > 3 ? std::atoi(argv[3]) : 100;
  if (reps <= 0 || (n != 12 && n != 9)) {
    std::fprintf(stderr, "N must be 12 or 9 and REPS positive\n");
    return 2;
  }
  try {
    const auto problems = steepwalk::qp::read_qp_file(argv[1]);
    return n == 12 ? run<12>(problems, reps) : run<9>(problems, reps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
