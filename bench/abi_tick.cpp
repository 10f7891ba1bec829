// The whole 1 kHz tick through the C ABI (sw_step: safety + estimation + motion generation + WBC with its QP), HyQ
// standing in the paper's 50° groove with the model's sensor frames (the measured torques are the previous
// command, the joint angles carry ±1 mrad of deterministic dither so that every tick solves a fresh QP).
// Reports the median and 99th percentile of the per-tick wall time and the allocations during the measured ticks
// (the tests' malloc guard). Under  valgrind --tool=callgrind --collect-atstart=no  only the measured loop is
// counted (it is bracketed by CALLGRIND_START_INSTRUMENTATION / TOGGLE_COLLECT), without its clock reads when
// --no-timing is given; scripts/callgrind-tick divides by the ticks.
// Usage: bench_abi_tick [--ticks N (20000)] [--no-timing]
#include "control_test_support.hpp"

#include <steepwalk/steepwalk.h>

#include "alloc_guard.hpp"

#include <valgrind/callgrind.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace steepwalk;

int main(int argc, char** argv) {
  long ticks = 20000;
  bool timing = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc) {
      ticks = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--no-timing") == 0) {
      timing = false;
    } else {
      std::fprintf(stderr, "usage: %s [--ticks N] [--no-timing]\n", argv[0]);
      return 2;
    }
  }
  if (ticks < 1) return 2;
  const control::WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
  const control::ControlInput stand = control::test::groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
  char error[256];
  sw_controller* c = sw_create(nullptr, error, sizeof error);
  if (c == nullptr) {
    std::fprintf(stderr, "sw_create: %s\n", error);
    return 1;
  }
  sw_terrain terrain{};
  for (int leg = 0; leg < 4; ++leg)
    for (int i = 0; i < 3; ++i) terrain.normal_W[leg][i] = stand.normal_W[static_cast<std::size_t>(leg)][i];
  terrain.mu = 0.5;
  if (sw_set_terrain(c, &terrain) != SW_OK) return 1;
  sw_sensors s{};
  for (int j = 0; j < 12; ++j) s.q_rad[j] = stand.q[j];
  s.base_quat_wxyz[0] = 1.0;
  s.base_acc_B[2] = 9.81;
  sw_command cmd{};
  // warm-up: initialisation and the first solves
  for (int k = 0; k < 200; ++k) {
    s.time_s += 1e-3;
    sw_step(c, &s, &cmd);
    std::memcpy(s.tau_Nm, cmd.tau_Nm, sizeof s.tau_Nm);
  }
  std::vector<double> ns(static_cast<std::size_t>(ticks));
  long not_ok = 0;
  testing::AllocationGuard guard;
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_TOGGLE_COLLECT;
  for (long k = 0; k < ticks; ++k) {
    s.time_s += 1e-3;
    const double dither = 1e-3 * std::sin(0.37 * static_cast<double>(k));
    for (int j = 0; j < 12; ++j) s.q_rad[j] = stand.q[j] + dither;
    std::chrono::steady_clock::time_point t0;
    if (timing) t0 = std::chrono::steady_clock::now();
    const int32_t st = sw_step(c, &s, &cmd);
    if (timing) ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    not_ok += st != SW_OK;
    std::memcpy(s.tau_Nm, cmd.tau_Nm, sizeof s.tau_Nm);
  }
  CALLGRIND_TOGGLE_COLLECT;
  CALLGRIND_STOP_INSTRUMENTATION;
  const testing::AllocationCounts a = guard.stop();
  sw_telemetry tel{};
  sw_get_telemetry(c, &tel);
  sw_destroy(c);
  double median = 0.0, p99 = 0.0;
  if (timing) {
    std::sort(ns.begin(), ns.end());
    median = ns[ns.size() / 2];
    p99 = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
  }
  std::printf("sw_step, 50 deg groove stand: %ld ticks, median %.0f ns, p99 %.0f ns, %ld not SW_OK, %zu allocations, "
              "last QP %d iterations\n",
              ticks, median, p99, not_ok, a.total(), tel.qp_iterations);
  std::printf("{\"ticks\": %ld, \"median_ns\": %.1f, \"p99_ns\": %.1f, \"not_ok\": %ld, \"allocations\": %zu, "
              "\"malloc_interposed\": %s, \"timing\": %s}\n",
              ticks, median, p99, not_ok, a.total(), testing::malloc_is_interposed() ? "true" : "false",
              timing ? "true" : "false");
  return not_ok == 0 && a.total() == 0 ? 0 : 1;
}
