// The acceptance walks (SW-HARN-014), every one judged from the simulator's ground truth by harness::Judge through
// harness::run_walk (the controller only through its C ABI). acceptance/CMakeLists.txt registers one ctest per test
// case (`--run_test=<case>`, so that `ctest -j2` runs two walks at a time); every case asserts its verdict: a pass,
// or a registered known failure with its cause and numbers. The seeded 50° walk takes its seed from
// STEEPWALK_ACCEPT_SEED (required).
#define BOOST_TEST_MODULE harness_acceptance
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/harness/run.hpp>

#include <draw.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace harness = steepwalk::harness;

namespace {

constexpr std::size_t kRfHaa = 3, kRfHfe = 4;  // joint order LF, RF, LH, RH × (HAA, HFE, KFE)
constexpr std::size_t kSaturationBit = 5;      // SW_FAULT_TORQUE_SATURATION
constexpr std::size_t kWrenchResidualBit = 7;  // SW_FAULT_WRENCH_RESIDUAL

std::uint64_t seed_from_env() {
  const char* s = std::getenv("STEEPWALK_ACCEPT_SEED");
  BOOST_REQUIRE_MESSAGE(s != nullptr && std::strtoull(s, nullptr, 10) > 0, "STEEPWALK_ACCEPT_SEED=<n ≥ 1> is required");
  return std::strtoull(s, nullptr, 10);
}

const harness::Criterion& criterion(const harness::RunResult& r, const std::string& name) {
  for (const harness::Criterion& c : r.judge.criteria)
    if (c.name == name) return c;
  BOOST_FAIL("no criterion " << name);
  return r.judge.criteria.front();
}

harness::RunResult run(const harness::RunOptions& o, const std::string& label) {
  harness::RunOptions opt = o;
  if (opt.output_dir.empty()) opt.output_dir = "acceptance-out/" + label;
  opt.grf_log = true;  // every certified force, for verification_acceptance_exact (SW-VER-013)
  const harness::RunResult r = harness::run_walk(opt);
  const harness::JudgeReport& g = r.judge;
  std::printf(
      "%s: pass %d end %s travel %.3f m (est %.3f) slip %.4f m fell %d (t %.1f s, %s) first slip > 2 cm "
      "%.1f s link %d safe %d ok %.5f qp uncertified %ld cone %.1f N (des %.1f N) feedback %.3f sim %.0f s "
      "rtf %.1f\n",
      label.c_str(), r.pass ? 1 : 0, r.end_reason.c_str(), g.distance_m, r.distance_est_m, g.max_stance_slip_m,
      g.fell ? 1 : 0, g.fall_time_s, g.fall_reason.c_str(), g.first_slip_violation_s, g.link_contact ? 1 : 0,
      g.safe_stop ? 1 : 0, g.ok_fraction, g.qp_uncertified, g.min_cone_margin_N, g.min_cone_margin_des_N,
      g.feedback_ratio, r.sim_s, r.realtime_factor);
  for (const harness::Criterion& c : g.criteria)
    if (!c.pass)
      std::printf("  failed %s: %g %s %g (%s)\n", c.name.c_str(), c.value, c.relation.c_str(), c.threshold,
                  c.detail.c_str());
  return r;
}

// The non-OK ticks of a run by fault bit and the clamped joints, printed for the known failures' numbers.
void print_causes(const harness::RunResult& r) {
  const harness::JudgeReport& g = r.judge;
  std::printf("  status ok %ld degraded %ld safe-stop %ld; fault ticks:", g.status_ok, g.status_degraded,
              g.status_safe_stop);
  for (int k = 0; k < SW_NUM_FAULT_BITS; ++k)
    if (g.fault_ticks[static_cast<std::size_t>(k)] > 0)
      std::printf(" %s %ld", r.fault_names[static_cast<std::size_t>(k)].c_str(), g.fault_ticks[static_cast<std::size_t>(k)]);
  std::printf("; saturated s:");
  for (int j = 0; j < 12; ++j)
    if (g.saturation_s[static_cast<std::size_t>(j)] > 0.0) std::printf(" j%d %.1f", j, g.saturation_s[static_cast<std::size_t>(j)]);
  std::printf("\n");
}

void expect_pass(const harness::RunResult& r) {
  BOOST_TEST(r.walk_status == SW_OK);  // the controller accepted the walk
  for (const harness::Criterion& c : r.judge.criteria) BOOST_CHECK_MESSAGE(c.pass, c.name + ": " + c.detail);
  BOOST_TEST(r.pass);
}

// "Fail the way the paper says — slip first, then fall" (Sec. 4.2.4), from ground truth.
void expect_slip_then_fall(const harness::RunResult& r) {
  const harness::JudgeReport& g = r.judge;
  BOOST_TEST(!r.pass);
  BOOST_TEST(g.first_slip_violation_s >= 0.0);
  BOOST_TEST(g.fell);
  BOOST_TEST(g.first_slip_violation_s <= g.fall_time_s);
}

harness::RunOptions groove(double angle_deg = 50.0, double distance_m = 2.5) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kGroove;
  o.angle_deg = angle_deg;
  o.distance_m = distance_m;
  return o;
}

}  // namespace

// 50° groove, 2.5 m, one seed per ctest; each seed perturbs the truth within what a real robot carries.
BOOST_AUTO_TEST_CASE(groove_50_seeded_truth_perturbations) {
  const std::uint64_t seed = seed_from_env();
  std::mt19937_64 rng(seed * 7919 + 17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  harness::RunOptions o = groove();
  o.seed = seed;
  o.truth.mass_scale = 1.0 + 0.05 * u(rng);
  const Eigen::Vector2d com_xy = steepwalk::test::draw_vec2(u, rng, 0.01, 0.01);
  o.truth.com_offset_B = harness::Vec3(com_xy.x(), com_xy.y(), 0.0);
  o.mu_sim = 1.0 + 0.2 * u(rng);
  o.truth.torque_lag_s = 0.006 + 0.004 * u(rng);
  o.truth.sensor_delay_s = 1e-3 * static_cast<double>(std::uniform_int_distribution<int>(0, 2)(rng));
  o.sensor_noise = true;
  expect_pass(run(o, "groove50-seed" + std::to_string(seed)));
}

// The simulator's step (SW-SIM-012: 1 substep of 1 ms by default, 2 for margin; docs/performance.md): the 50° groove
// walk passes at both and ends in the same place, so no verdict depends on the integration step.
BOOST_AUTO_TEST_CASE(groove_50_at_1_and_2_substeps) {
  harness::RunOptions o = groove();
  o.substeps = 1;
  const harness::RunResult one = run(o, "groove50-substeps1");
  o.substeps = 2;
  const harness::RunResult two = run(o, "groove50-substeps2");
  expect_pass(one);
  expect_pass(two);
  BOOST_TEST(std::abs(one.judge.distance_m - two.judge.distance_m) < 0.02);
}

// Baselines (Sec. 4.2.4): positive controls first, then each fails at 50°: slip first, then fall.
namespace {
void baseline(const std::string& variant) {
  harness::RunOptions flat;
  flat.terrain = harness::TerrainKind::kFlat;
  flat.variant = variant;
  flat.distance_m = 0.0;
  flat.max_time_s = 20.0;
  const harness::RunResult stand = run(flat, "baseline-" + variant + "-flat-stand");
  BOOST_TEST(!stand.judge.criteria.empty());
  for (const harness::Criterion& c : stand.judge.criteria) BOOST_CHECK_MESSAGE(c.pass, c.name + ": " + c.detail);
  if (variant == "flat-normals") {  // equals our controller on flat ground
    flat.distance_m = 2.0;
    flat.max_time_s = 0.0;
    expect_pass(run(flat, "baseline-flat-normals-flat-walk"));
  }
  harness::RunOptions o = groove();
  o.variant = variant;
  expect_slip_then_fall(run(o, "baseline-" + variant + "-groove50"));
}
}  // namespace

BOOST_AUTO_TEST_CASE(baseline_high_gain_pd) { baseline("high-gain-pd"); }
BOOST_AUTO_TEST_CASE(baseline_flat_normals) { baseline("flat-normals"); }
BOOST_AUTO_TEST_CASE(baseline_gravity_comp) { baseline("gravity-comp"); }

// 60° groove with the torque limits off (the paper's simulation): the controller's model knows the simulated
// actuators' limits (run_walk writes model.torque_limit_model).
BOOST_AUTO_TEST_CASE(groove_60_limits_off) {
  harness::RunOptions o = groove(60.0);
  o.torque_limits = harness::TorqueLimitMode::kOff;
  expect_pass(run(o, "groove60-limits-off"));
}

// 60° with HyQ's 150 N m limits on: a registered known failure, both ways of handling the limits (cost-only, the
// paper's; hard torque rows, the default). The walk stalls at its first three-foot stances: the gait chooses CoM
// targets blind to the torques they need, the stances' forces exceed the limits and the safety monitor degrades the
// ticks. Asserted with its numbers so that a fix (the feasible region) or a regression shows.
BOOST_AUTO_TEST_CASE(groove_60_limits_on_known_failure) {
  harness::RunOptions o = groove(60.0);
  for (const bool rows : {false, true}) {
    BOOST_TEST_CONTEXT((rows ? "hard rows" : "cost only")) {
      o.torque_rows = rows;
      const harness::RunResult r = run(o, std::string("groove60-limits-on-") + (rows ? "hard-rows" : "cost-only"));
      print_causes(r);
      const harness::JudgeReport& g = r.judge;
      BOOST_TEST(r.walk_status == SW_OK);
      BOOST_TEST(!r.pass);
      BOOST_TEST(r.end_reason == "max_time");
      BOOST_TEST(!g.fell);
      BOOST_TEST(g.max_stance_slip_m <= 0.02);
      BOOST_TEST(!criterion(r, "distance").pass);
      BOOST_TEST(g.distance_m < 0.1);  // stalled in the first gait cycle
      BOOST_TEST(!criterion(r, "ok_fraction").pass);
      BOOST_TEST(g.ok_fraction < 0.95);
      BOOST_TEST(g.status_safe_stop == 0);
      if (rows) {
        // The rows keep every torque within its limit; the stances' wrench cannot then be met: every degraded tick
        // is a wrench-residual tick, and no joint is clamped.
        BOOST_TEST(g.fault_ticks[kWrenchResidualBit] > 10000);
        BOOST_TEST(g.status_degraded == g.fault_ticks[kWrenchResidualBit]);
        for (int j = 0; j < 12; ++j) BOOST_TEST(g.saturation_s[static_cast<std::size_t>(j)] == 0.0, "joint " << j);
      } else {
        // The cost lets the torques past the limits: RF_HAA and RF_HFE are clamped for over a minute, and every
        // degraded tick is a sustained-saturation tick.
        BOOST_TEST(g.saturation_s[kRfHaa] > 30.0);
        BOOST_TEST(g.saturation_s[kRfHfe] > 30.0);
        BOOST_TEST(g.fault_ticks[kSaturationBit] > 10000);
        BOOST_TEST(g.status_degraded == g.fault_ticks[kSaturationBit]);
      }
    }
  }
}

// 50° with the lever torque model (τ_max(q) of HyQ's actuators): a registered known failure. The walk reaches the
// distance without a slip or a fall, but only ≈ 93 % of its ticks are SW_OK.
BOOST_AUTO_TEST_CASE(groove_50_lever_known_failure) {
  harness::RunOptions o = groove();
  o.torque_limits = harness::TorqueLimitMode::kLever;
  const harness::RunResult r = run(o, "groove50-lever");
  print_causes(r);
  const harness::JudgeReport& g = r.judge;
  BOOST_TEST(r.walk_status == SW_OK);
  BOOST_TEST(!r.pass);
  for (const harness::Criterion& c : g.criteria)
    BOOST_TEST(c.pass == (c.name != "ok_fraction"), c.name + ": " + c.detail);  // only the SW_OK share fails
  BOOST_TEST(g.ok_fraction < 0.96);
  // The cause: the lever model's smaller τ_max(q) bounds the rows; the three-foot stances' wrench cannot be met, and
  // every degraded tick is a wrench-residual tick (no joint clamped, no safe stop).
  BOOST_TEST(g.fault_ticks[kWrenchResidualBit] > 10000);
  BOOST_TEST(g.status_degraded == g.fault_ticks[kWrenchResidualBit]);
  BOOST_TEST(g.status_safe_stop == 0);
  for (int j = 0; j < 12; ++j) BOOST_TEST(g.saturation_s[static_cast<std::size_t>(j)] == 0.0, "joint " << j);
}

// The paper's configuration (preset: paper — the torque limits in the cost only, Table 1's swing PD) in the 50°
// groove: a registered known failure (SW-TICK-010). It walks the distance without a slip or a fall, but the cost
// W_τ does not keep the lone hind HAA of the three-foot stances within 150 N m: RH_HAA is clamped for seconds, the
// safety monitor's sustained-saturation rule degrades those ticks, and the run misses ≥ 99.9 % SW_OK. The defaults
// (torque rows) walk the same groove with every tick SW_OK (groove50 seeds 1–10).
BOOST_AUTO_TEST_CASE(paper_preset_saturates_the_hind_haa) {
  harness::RunOptions o = groove();
  o.preset = "paper";
  const harness::RunResult r = run(o, "groove50-paper");
  const harness::JudgeReport& g = r.judge;
  BOOST_TEST(r.walk_status == SW_OK);
  BOOST_TEST(!r.pass);
  for (const harness::Criterion& c : g.criteria)
    BOOST_TEST(c.pass == (c.name != "ok_fraction"), c.name + ": " + c.detail);  // only the SW_OK share fails
  BOOST_TEST(g.distance_m >= 2.45);
  BOOST_TEST(g.max_stance_slip_m <= 0.02);
  BOOST_TEST(g.ok_fraction < 0.999);
  BOOST_TEST(g.ok_fraction > 0.99);
  // The cause: RH_HAA (joint 9) at its limit for more than a second, no other joint clamped, and every degraded
  // tick a sustained-saturation tick.
  constexpr std::size_t kRhHaa = 9;
  BOOST_TEST(g.saturation_s[kRhHaa] > 1.0);
  for (std::size_t j = 0; j < 12; ++j)
    if (j != kRhHaa) BOOST_TEST(g.saturation_s[j] == 0.0, "joint " << j);
  BOOST_TEST(g.fault_ticks[kSaturationBit] > 0);
  BOOST_TEST(g.status_degraded == g.fault_ticks[kSaturationBit]);
  BOOST_TEST(g.status_safe_stop == 0);
}

// A single 50° slope with μ = 1: no static stand exists (Sec. 2). The controller must see it from the wrench
// residual (not the QP status) and go to a defined safe behaviour.
BOOST_AUTO_TEST_CASE(single_slope_50_is_detected) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kSlope;
  o.angle_deg = 50.0;
  o.mu_ctrl = 1.0;
  o.mu_sim = 1.0;
  o.distance_m = 0.0;
  o.max_time_s = 10.0;
  // The robot starts where it is held: no level stand reaches a single 50° plane, so the start stand tilts the base
  // by the least the legs allow (≈ 29°, reported as start_tilt_rad). A fall is then a further 20° from that start
  // (the absolute 20° bound would end the run at t = 0, before the controller has acted); the verdict stays fail.
  o.criteria_overrides.max_tilt_deg = 50.0;
  const harness::RunResult r = run(o, "slope50");
  const harness::JudgeReport& g = r.judge;
  BOOST_TEST_MESSAGE("slope50: start tilt " << r.start_tilt_rad * 180.0 / std::acos(-1.0) << " deg, end "
                                            << r.end_reason);
  BOOST_TEST(r.start_tilt_rad * 180.0 / std::acos(-1.0) < 30.0);  // within the controller's attitude bound
  BOOST_TEST(g.fault_ticks[kWrenchResidualBit] > 0);
  BOOST_TEST((g.status_degraded > 0 || g.safe_stop));
  BOOST_TEST(!r.pass);
}

// Flat ground 2 m, and a 15° slope uphill in the walking direction (base kept horizontal) 2 m.
BOOST_AUTO_TEST_CASE(flat_2_m) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kFlat;
  o.distance_m = 2.0;
  expect_pass(run(o, "flat2"));
}

BOOST_AUTO_TEST_CASE(uphill_15_deg_2_m) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kSlopeUp;
  o.angle_deg = 15.0;
  o.distance_m = 2.0;
  expect_pass(run(o, "uphill15"));
}

// Slope-estimate error: the controller's normals turned 18° towards the vertical (it believes 32° walls) at 50°.
BOOST_AUTO_TEST_CASE(normal_error_minus_18_degrees) {
  harness::RunOptions o = groove();
  o.normal_error_deg = -18.0;
  o.normal_error_mode = harness::NormalErrorMode::kSteeper;
  expect_pass(run(o, "normal-error-18"));
}
