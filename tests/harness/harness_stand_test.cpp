// Closed-loop stands through the C ABI (harness::run_walk): the controller holds HyQ in the 50° groove (controller
// μ 0.5, wall μ 1.0, torque limits and sensor noise on) and on flat ground for 5 s, and the ground-truth judge
// passes every stand criterion. A walk request that the controller refuses (SW_ERR_NOT_READY) is a failed run: the
// distance criterion fails, as it must.
#define BOOST_TEST_MODULE harness_stand
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/harness/certificate_log.hpp>
#include <steepwalk/harness/run.hpp>

#include <bit>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace harness = steepwalk::harness;

namespace {

harness::RunResult stand(harness::TerrainKind terrain, double seconds, std::uint64_t seed, double distance = 0.0) {
  harness::RunOptions o;
  o.terrain = terrain;
  o.angle_deg = 50.0;
  o.distance_m = distance;
  o.max_time_s = seconds;
  o.seed = seed;
  const harness::RunResult r = harness::run_walk(o);
  const harness::JudgeReport& g = r.judge;
  std::printf(
      "%s %.0f s seed %llu: pass %d end %s slip %.5f m drop %.5f m roll %.3f pitch %.3f deg ok %.5f "
      "cone %.1f N (des %.1f N) feedback %.3f qp iters %.2f/%d kkt %.2e tick p50 %.1f us rtf %.1f\n",
      harness::terrain_name(terrain), seconds, static_cast<unsigned long long>(seed), r.pass ? 1 : 0,
      r.end_reason.c_str(), g.max_stance_slip_m, g.max_base_drop_m, g.max_abs_roll_deg, g.max_abs_pitch_deg,
      g.ok_fraction, g.min_cone_margin_N, g.min_cone_margin_des_N, g.feedback_ratio, g.qp_iterations_mean,
      g.qp_iterations_max, g.qp_kkt_max, g.tick_time.p50_us, r.realtime_factor);
  for (const harness::Criterion& c : g.criteria)
    if (!c.pass)
      std::printf("  failed %s: %g %s %g (%s)\n", c.name.c_str(), c.value, c.relation.c_str(), c.threshold,
                  c.detail.c_str());
  return r;
}

void expect_stand_holds(const harness::RunResult& r, double seconds) {
  const harness::JudgeReport& g = r.judge;
  BOOST_TEST(r.pass);
  BOOST_TEST(r.end_reason == "max_time");
  BOOST_TEST(r.sim_s == seconds, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(g.ticks >= static_cast<long>(seconds * 1000.0) - 1);
  BOOST_TEST(!g.fell);
  BOOST_TEST(g.max_stance_slip_m < 0.005);  // a stand should not creep: well inside the walk's 2 cm
  BOOST_TEST(std::abs(g.distance_m) < 0.01);
  BOOST_TEST(g.max_base_drop_m < 0.02);
  BOOST_TEST(!g.link_contact);
  BOOST_TEST(!g.safe_stop);
  BOOST_TEST(g.qp_uncertified == 0);
  BOOST_TEST(g.min_cone_margin_N > 0.0);                               // simulated forces strictly inside the true cone
  for (int k = 0; k < 4; ++k) BOOST_TEST(g.stances_per_foot[k] == 1);  // no foot ever lost contact
}

}  // namespace

BOOST_AUTO_TEST_CASE(stands_5_s_in_the_50_degree_groove_through_the_abi) {
  for (const std::uint64_t seed : {1ull, 2ull}) {
    BOOST_TEST_CONTEXT("seed " << seed) { expect_stand_holds(stand(harness::TerrainKind::kGroove, 5.0, seed), 5.0); }
  }
}

BOOST_AUTO_TEST_CASE(stands_5_s_on_flat_ground_through_the_abi) {
  expect_stand_holds(stand(harness::TerrainKind::kFlat, 5.0, 3), 5.0);
}

// A walk the controller refuses is a failed run, not a crash or a hang: a safety configuration that reads every gyro
// sample as out of range (max_gyro_rad_s 1e-6) latches the monitor's stop, sw_walk answers SW_ERR_NOT_READY to
// every request (the harness asks once a second), and the judge fails the distance criterion.
BOOST_AUTO_TEST_CASE(a_refused_walk_fails_the_distance_criterion) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kGroove;
  o.distance_m = 0.5;
  o.max_time_s = 3.0;
  o.linger_s = 3.0;  // stay for the whole run after the safe stop: every request is refused
  o.controller_yaml = "safety:\n  max_gyro_rad_s: 1.0e-6\n";
  const harness::RunResult r = harness::run_walk(o);
  BOOST_TEST(r.walk_status == SW_ERR_NOT_READY);
  BOOST_TEST(!r.pass);
  BOOST_TEST(r.judge.safe_stop);
  bool distance_failed = false;
  bool distance_judged = false;
  for (const harness::Criterion& c : r.judge.criteria)
    if (c.name == "distance") {
      distance_judged = true;
      distance_failed = !c.pass;
    }
  BOOST_TEST(distance_judged);
  BOOST_TEST(distance_failed);
  BOOST_TEST(std::abs(r.judge.distance_m) < 0.05);
}

BOOST_AUTO_TEST_CASE(invalid_options_are_rejected_naming_the_value) {
  harness::RunOptions o;
  o.angle_deg = 75.0;
  BOOST_CHECK_EXCEPTION(harness::run_walk(o), std::invalid_argument, [](const std::invalid_argument& e) {
    return std::string(e.what()).find("angle_deg") != std::string::npos;
  });
  o = harness::RunOptions{};
  o.variant = "fast";
  BOOST_CHECK_EXCEPTION(harness::run_walk(o), std::invalid_argument, [](const std::invalid_argument& e) {
    return std::string(e.what()).find("fast") != std::string::npos;
  });
}

BOOST_AUTO_TEST_CASE(a_controller_that_cannot_be_created_is_a_failed_run) {
  harness::RunOptions o;
  o.distance_m = 0.0;
  o.max_time_s = 1.0;
  o.controller_yaml = "no_such_key: 1\n";
  const harness::RunResult r = harness::run_walk(o);
  BOOST_TEST(r.end_reason == "create_failed");
  BOOST_TEST(!r.pass);
  BOOST_TEST(r.controller_error.find("no_such_key") != std::string::npos);
}

// The controller knows the simulated actuators: run_walk writes the torque-limit mode into the controller's
// configuration (model.torque_limit_model, copied to controller.yaml), and nothing else the run does not change.
BOOST_AUTO_TEST_CASE(the_torque_limit_mode_reaches_the_controller) {
  struct Case {
    harness::TorqueLimitMode mode;
    const char* yaml;  // expected line of controller.yaml, or nullptr for none written
  };
  for (const Case& c : {Case{harness::TorqueLimitMode::kOff, "  torque_limit_model: none"},
                        Case{harness::TorqueLimitMode::kLever, "  torque_limit_model: lever"},
                        Case{harness::TorqueLimitMode::kOn, nullptr}}) {
    harness::RunOptions o;
    o.terrain = harness::TerrainKind::kFlat;
    o.distance_m = 0.0;
    o.max_time_s = 0.5;
    o.torque_limits = c.mode;
    o.output_dir = std::string("harness_stand_limits_") + harness::torque_limit_name(c.mode);
    const harness::RunResult r = harness::run_walk(o);
    BOOST_TEST_CONTEXT("mode " << harness::torque_limit_name(c.mode)) {
      BOOST_TEST(r.pass);  // a stand holds in every mode
      std::ifstream f(std::filesystem::path(o.output_dir) / "controller.yaml");
      if (c.yaml != nullptr) {
        BOOST_REQUIRE(f.good());
        std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        BOOST_TEST(text == std::string("model:\n") + c.yaml + "\n");  // nothing but what the run changes
        BOOST_TEST(r.controller_config == text);
      } else {
        // The default (urdf) run changes nothing: the controller is the defaults (an empty configuration), and no
        // file is written.
        BOOST_TEST(!f.good());
        BOOST_TEST(r.controller_config.empty());
        BOOST_TEST(r.controller_config_path.empty());
      }
    }
  }
  // An extra YAML with its own model section then collides: the duplicate key is an error naming it.
  harness::RunOptions o;
  o.distance_m = 0.0;
  o.max_time_s = 0.5;
  o.torque_limits = harness::TorqueLimitMode::kOff;
  o.controller_yaml = "model:\n  torque_limit_model: urdf\n";
  const harness::RunResult r = harness::run_walk(o);
  BOOST_TEST(r.end_reason == "create_failed");
  BOOST_TEST(!r.controller_error.empty());
}

// SW-ABI-041, SW-HARN-016: a short groove walk logs every move-CoM target once (sequence 1, 2, …), each with the
// three stance legs other than its swing leg, the configured d, claimed margins that put the target inside its
// triangle and region, and a grf.bin record of every controlled tick (all certified; three contacts while a leg
// swings, four otherwise).
BOOST_AUTO_TEST_CASE(a_walk_logs_every_target_and_every_grf_record) {
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kGroove;
  o.distance_m = 0.15;
  o.max_time_s = 60.0;
  o.output_dir = "harness-stand-out/certificate-logs";
  o.grf_log = true;
  const harness::RunResult r = harness::run_walk(o);
  BOOST_TEST(r.walk_status == SW_OK);
  BOOST_REQUIRE(!r.plan_log_path.empty());
  const std::vector<harness::PlanRow> plans = harness::read_plans(r.plan_log_path);
  BOOST_TEST_MESSAGE(plans.size() << " targets, " << r.judge.ticks << " ticks");
  BOOST_TEST(plans.size() >= 4u);  // one gait cycle at least
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const harness::PlanRow& p = plans[k];
    BOOST_TEST_CONTEXT("target " << k) {
      BOOST_TEST(p.sequence == k + 1);
      BOOST_TEST(p.stability_margin_m == 0.09);
      int expect = 0;
      for (int leg : p.stance_leg) {
        if (expect == p.swing_leg) ++expect;
        BOOST_TEST(leg == expect);
        ++expect;
      }
      BOOST_TEST(p.triangle_margin_m > 0.05);
      BOOST_TEST(p.region_valid);
      BOOST_TEST(p.region_margin_m > 0.0);
      BOOST_TEST(p.region_xy.size() >= 3u);
      if (k > 0) BOOST_TEST(p.t_s > plans[k - 1].t_s);
    }
  }
  long ticks = 0, uncertified = 0, three = 0, four = 0, other = 0;
  harness::read_grf_log(r.grf_log_path, [&](const harness::GrfTick& t) {
    ++ticks;
    if (!t.certified) ++uncertified;
    const int n = std::popcount(static_cast<unsigned>(t.mask));
    (n == 3 ? three : n == 4 ? four : other) += 1;
  });
  BOOST_TEST(ticks >= r.judge.ticks - 2);
  BOOST_TEST(uncertified == 0);
  BOOST_TEST(three > 1000);
  BOOST_TEST(four > 1000);
  BOOST_TEST(other == 0);
}
