// The groove-walk judge on scripted cases (a slip, a fall, a link contact, statuses, QP, cones, feedback ratio,
// saturation) and on the simulator's own ground truth (a robot whose trunk touches the ground; feet sliding down
// a slope that cannot hold them); the truth perturbations and the operator's terrain of the harness options.
#define BOOST_TEST_MODULE harness_unit
#define BOOST_TEST_DYN_LINK
#include <boost/test/unit_test.hpp>

#include <steepwalk/harness/certificate_log.hpp>
#include <steepwalk/harness/judge.hpp>
#include <steepwalk/harness/run.hpp>
#include <steepwalk/harness/start.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <unistd.h>

namespace harness = steepwalk::harness;
namespace sim = steepwalk::sim;
namespace model = steepwalk::model;
using harness::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A robot standing still: every foot in contact with 200 N along +z, no slip.
harness::TruthSample standing(double t) {
  harness::TruthSample s;
  s.time_s = t;
  s.base_pos_W = Vec3(0.0, 0.0, 0.6);
  s.com_W = Vec3(0.0, 0.0, 0.6);
  for (int k = 0; k < harness::kNumLegs; ++k) {
    s.foot_contact[k] = true;
    s.foot_force_W[k] = Vec3(0.0, 0.0, 200.0);
    s.foot_normal_W[k] = Vec3::UnitZ();
  }
  for (int j = 0; j < harness::kNumJoints; ++j) {
    s.tau_cmd_Nm[j] = 10.0;
    s.tau_limit_Nm[j] = 150.0;
  }
  return s;
}

harness::ControllerSample nominal_controller() {
  harness::ControllerSample c;
  c.step_status = SW_OK;
  c.have_telemetry = true;
  c.telemetry.qp_status = 0;
  c.telemetry.qp_iterations = 5;
  c.telemetry.qp_kkt_residual = 1e-12;
  for (int k = 0; k < harness::kNumLegs; ++k) {
    c.telemetry_ext.stance[k] = 1;
    c.telemetry.grf_des_W[k][2] = 200.0;
  }
  for (int j = 0; j < harness::kNumJoints; ++j) {
    c.command.tau_Nm[j] = 10.0;
    c.telemetry_ext.tau_pd_Nm[j] = 1.0;
  }
  c.tick_wall_s = 20e-6;
  return c;
}

const harness::Criterion& criterion(const harness::JudgeReport& r, const std::string& name) {
  for (const harness::Criterion& c : r.criteria)
    if (c.name == name) return c;
  BOOST_FAIL("no criterion " + name);
  return r.criteria.front();
}

harness::JudgeCriteria stand_criteria() {
  harness::JudgeCriteria c;
  c.distance_m = 0.0;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_quiet_stand_passes_every_criterion) {
  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  const harness::ControllerSample c = nominal_controller();
  for (int i = 1; i <= 1000; ++i) judge.observe(standing(i * 1e-3), &c);
  judge.finish(standing(1.0));
  const harness::JudgeReport r = judge.report();
  for (const harness::Criterion& x : r.criteria) BOOST_CHECK_MESSAGE(x.pass, x.name + ": " + x.detail);
  BOOST_TEST(r.pass);
  BOOST_TEST(r.ticks == 1000);
  BOOST_TEST(r.ok_fraction == 1.0);
  // Feedback ratio of the scripted torques: |τ_PD| = 1 of |τ| = 10 on every stance joint.
  BOOST_TEST(r.feedback_ratio == 0.1, boost::test_tools::tolerance(1e-12));
  // Cone margin on the true cone: μ f_n − |f_t| = 1.0 · 200 − 0 (simulated) and 0.5 · 200 (desired).
  BOOST_TEST(r.min_cone_margin_N == 200.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.min_cone_margin_des_N == 100.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.stances.size() == 4u);  // one open stance per foot, closed at the end
  for (const harness::StanceRecord& s : r.stances) BOOST_TEST((s.open && s.controller_stance));
  BOOST_TEST(r.tick_time.samples == 1000);
  BOOST_TEST(std::abs(r.tick_time.p50_us - 20.0) <= 1.0);
}

BOOST_AUTO_TEST_CASE(a_scripted_slip_is_measured_per_stance_at_liftoff) {
  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  const harness::ControllerSample c = nominal_controller();
  // LH slides 3 cm during its first stance (0 … 0.5 s), lifts off, touches down and holds (slip resets).
  double t = 0.0;
  for (int i = 1; i <= 1500; ++i) {
    t = i * 1e-3;
    harness::TruthSample s = standing(t);
    if (i <= 500) s.foot_slip_m[2] = 0.03 * i / 500.0;
    if (i > 500 && i <= 700) {
      s.foot_contact[2] = false;
      s.foot_force_W[2].setZero();
      s.foot_slip_m[2] = 0.0;
    }
    if (i > 700) s.foot_slip_m[2] = 0.001;
    judge.observe(s, &c);
  }
  judge.finish(standing(t));
  const harness::JudgeReport r = judge.report();
  BOOST_TEST(r.max_slip_per_foot_m[2] == 0.03, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.max_stance_slip_m == 0.03, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.stances_per_foot[2] == 2);
  BOOST_TEST(r.max_slip_per_foot_m[0] == 0.0);
  // The violation is first seen while the foot still slides: 0.02 m at tick 334 (0.03 · 334 / 500 > 0.02).
  BOOST_TEST(r.first_slip_violation_s > 0.3);
  BOOST_TEST(r.first_slip_violation_s < 0.34);
  BOOST_TEST(!criterion(r, "stance_slip").pass);
  BOOST_TEST(!r.pass);
  BOOST_TEST(criterion(r, "no_fall").pass);
  // The closed stance of LH ended at its lift-off (0.501 s).
  bool found = false;
  for (const harness::StanceRecord& s : r.stances)
    if (s.leg == 2 && !s.open) {
      found = true;
      BOOST_TEST(s.t_liftoff_s == 0.501, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(s.slip_m == 0.03, boost::test_tools::tolerance(1e-12));
    }
  BOOST_TEST(found);
}

BOOST_AUTO_TEST_CASE(a_slip_just_below_the_limit_passes) {
  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  const harness::ControllerSample c = nominal_controller();
  for (int i = 1; i <= 100; ++i) {
    harness::TruthSample s = standing(i * 1e-3);
    s.foot_slip_m[1] = 0.0199;
    judge.observe(s, &c);
  }
  judge.finish(standing(0.1));
  BOOST_TEST(criterion(judge.report(), "stance_slip").pass);
}

BOOST_AUTO_TEST_CASE(falls_by_roll_pitch_and_drop_are_detected) {
  struct Case {
    const char* name;
    Vec3 rpy;
    double z;
  };
  for (const Case& k : {Case{"roll", Vec3(20.5 * kDeg, 0, 0), 0.6}, Case{"pitch", Vec3(0, -21.0 * kDeg, 0), 0.6},
                        Case{"drop", Vec3::Zero(), 0.6 - 0.151}}) {
    BOOST_TEST_CONTEXT(k.name) {
      harness::Judge judge(stand_criteria());
      judge.start(standing(0.0));
      for (int i = 1; i <= 200; ++i) {
        harness::TruthSample s = standing(i * 1e-3);
        if (i >= 100) {  // the fall happens at tick 100
          s.base_rpy_rad = k.rpy;
          s.base_pos_W.z() = k.z;
        }
        judge.observe(s, nullptr);
        BOOST_TEST(judge.fell() == (i >= 100));
      }
      const harness::JudgeReport r = judge.report();
      BOOST_TEST(r.fell);
      BOOST_TEST(r.fall_time_s == 0.1, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(r.fall_reason.find(k.name == std::string("drop") ? "below" : k.name) != std::string::npos);
      BOOST_TEST(!criterion(r, "no_fall").pass);
    }
  }
  // 19.9° and 0.149 m are not falls.
  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  harness::TruthSample s = standing(0.001);
  s.base_rpy_rad = Vec3(19.9 * kDeg, -19.9 * kDeg, 3.0);
  s.base_pos_W.z() = 0.6 - 0.149;
  judge.observe(s, nullptr);
  BOOST_TEST(!judge.fell());
}

BOOST_AUTO_TEST_CASE(a_scripted_link_contact_is_detected_and_named) {
  harness::JudgeCriteria crit = stand_criteria();
  crit.sphere_names = harness::hyq_sphere_names(model::HyqModel{});
  harness::Judge judge(crit);
  judge.start(standing(0.0));
  const harness::ControllerSample c = nominal_controller();
  for (int i = 1; i <= 100; ++i) {
    harness::TruthSample s = standing(i * 1e-3);
    if (i >= 50 && i < 60) s.link_contact_mask = std::uint64_t{1} << 7;  // sphere 7: LF shin (after 4 feet, 2 thigh)
    judge.observe(s, &c);
  }
  const harness::JudgeReport r = judge.report();
  BOOST_TEST(r.link_contact);
  BOOST_TEST(r.link_contact_ticks == 10);
  BOOST_TEST(r.first_link_contact_s == 0.05, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.link_contact_names.size() == 1u);
  BOOST_TEST(r.link_contact_names.at(0).rfind("LF_shin", 0) == 0u);
  BOOST_TEST(!criterion(r, "no_link_contact").pass);
}

BOOST_AUTO_TEST_CASE(statuses_faults_and_qp_certification_are_counted) {
  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  for (int i = 1; i <= 2000; ++i) {
    harness::ControllerSample c = nominal_controller();
    if (i == 10 || i == 11) c.step_status = SW_DEGRADED;  // 2 of 2000: 99.9 % OK exactly
    if (i == 20) {
      c.telemetry.qp_status = 5;  // max iterations
      c.command.faults = SW_FAULT_QP | SW_FAULT_HALT;
    }
    judge.observe(standing(i * 1e-3), &c);
  }
  harness::JudgeReport r = judge.report();
  BOOST_TEST(r.ok_fraction == 0.999, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(criterion(r, "ok_fraction").pass);
  BOOST_TEST(r.qp_uncertified == 1);
  BOOST_TEST(r.qp_status_counts.at(5) == 1);
  BOOST_TEST(!criterion(r, "qp_certified").pass);
  BOOST_TEST(r.fault_ticks[6] == 1);   // SW_FAULT_QP is bit 6
  BOOST_TEST(r.fault_ticks[17] == 1);  // SW_FAULT_HALT is bit 17
  BOOST_TEST(criterion(r, "no_safe_stop").pass);
  // One more non-OK tick drops below 99.9 %, and a safe stop fails its criterion.
  harness::ControllerSample c = nominal_controller();
  c.step_status = SW_SAFE_STOP;
  judge.observe(standing(2.001), &c);
  r = judge.report();
  BOOST_TEST(!criterion(r, "ok_fraction").pass);
  BOOST_TEST(!criterion(r, "no_safe_stop").pass);
  BOOST_TEST(r.first_safe_stop_s == 2.001, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(judge.safe_stop());
}

BOOST_AUTO_TEST_CASE(travel_criterion_is_distance_minus_5_cm) {
  harness::JudgeCriteria crit;
  crit.distance_m = 1.0;
  for (const double travel : {0.949, 0.951}) {
    harness::Judge judge(crit);
    judge.start(standing(0.0));
    harness::TruthSample s = standing(1.0);
    s.base_pos_W.x() += travel;
    judge.observe(s, nullptr);
    const harness::JudgeReport r = judge.report();
    BOOST_TEST(r.distance_m == travel, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(criterion(r, "distance").pass == (travel >= 0.95));
  }
}

BOOST_AUTO_TEST_CASE(cone_margins_saturation_and_unscored_light_forces) {
  // A force 30° off the normal: margin μ f_n − |f_t| = μ |f| cos 30° − |f| sin 30°.
  const Vec3 n = Vec3(0.0, -std::sin(0.5), std::cos(0.5));
  const Vec3 t1 = n.cross(Vec3::UnitX()).normalized();
  const Vec3 f = 100.0 * (std::cos(30 * kDeg) * n + std::sin(30 * kDeg) * t1);
  BOOST_TEST(harness::cone_margin(f, n, 1.0) == 100.0 * (std::cos(30 * kDeg) - 0.5), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(harness::cone_margin(f, n, 0.5) < 0.0);

  harness::Judge judge(stand_criteria());
  judge.start(standing(0.0));
  harness::ControllerSample c = nominal_controller();
  harness::TruthSample s = standing(0.001);
  s.foot_force_W[0] = f;
  s.foot_normal_W[0] = n;
  s.foot_force_W[1] = Vec3(10.0, 0.0, 15.0);  // below cone_min_normal_N (20 N): not scored
  s.tau_cmd_Nm[4] = -150.0;                   // RF HFE at its limit for 3 ticks
  for (int i = 1; i <= 3; ++i) {
    s.time_s = i * 1e-3;
    judge.observe(s, &c);
  }
  const harness::JudgeReport r = judge.report();
  BOOST_TEST(r.min_cone_margin_N == 100.0 * (std::cos(30 * kDeg) - 0.5), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.min_cone_margin_leg == 0);
  BOOST_TEST(r.saturation_s[4] == 3e-3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.saturation_s[3] == 0.0);
}

BOOST_AUTO_TEST_CASE(invalid_criteria_are_rejected_naming_the_value) {
  harness::JudgeCriteria c;
  c.mu_sim = 0.0;
  BOOST_CHECK_EXCEPTION(harness::Judge{c}, std::invalid_argument, [](const std::invalid_argument& e) {
    return std::string(e.what()).find("mu_sim") != std::string::npos;
  });
  c = harness::JudgeCriteria{};
  c.distance_m = -1.0;
  BOOST_CHECK_THROW(harness::Judge{c}, std::invalid_argument);
}

// ---- the judge on the simulator's own ground truth ----

BOOST_AUTO_TEST_CASE(a_trunk_touching_the_ground_is_seen_by_truth_sample) {
  const model::HyqModel m;
  sim::Simulator s(m, sim::Terrain::flat());
  BOOST_TEST(harness::truth_sample(s).link_contact_mask == 0u);  // the default stand: feet only
  sim::State st = s.state();
  st.p_WB.z() = 0.05;  // trunk box bottom (−0.10 in B) 5 cm into the ground
  s.reset(st);
  const harness::TruthSample t = harness::truth_sample(s);
  BOOST_TEST(t.link_contact_mask != 0u);
  harness::JudgeCriteria crit = stand_criteria();
  crit.sphere_names = harness::hyq_sphere_names(m);
  harness::Judge judge(crit);
  judge.start(t);
  judge.observe(t, nullptr);
  const harness::JudgeReport r = judge.report();
  BOOST_TEST(r.link_contact);
  bool trunk = false;
  for (const std::string& n : r.link_contact_names) trunk = trunk || n.rfind("trunk", 0) == 0;
  BOOST_TEST(trunk);
}

BOOST_AUTO_TEST_CASE(feet_sliding_down_a_50_degree_slope_are_judged_slipping) {
  // A single 50° plane with μ = 1 cannot hold a static stand (Sec. 2): held by a stiff joint PD, the robot slides.
  const model::HyqModel m;
  sim::Simulator s(m, sim::Terrain::inclined(50.0 * kDeg));
  const model::JointVector q_ref = s.state().q;
  const model::JointVector tau_hold = harness::holding_torques(s);
  s.set_applied_torques(tau_hold);
  harness::Judge judge(stand_criteria());
  judge.start(harness::truth_sample(s));
  sw_sensors sensors = s.step(tau_hold);
  for (int i = 0; i < 2000; ++i) {
    model::JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = tau_hold[j] + 3000.0 * (q_ref[j] - sensors.q_rad[j]) - 30.0 * sensors.qd_rad_s[j];
    sensors = s.step(tau);
    judge.observe(harness::truth_sample(s), nullptr);
  }
  judge.finish(harness::truth_sample(s));
  const harness::JudgeReport r = judge.report();
  std::printf("slope 50 deg: max stance slip %.4f m, first violation %.3f s, fell %d\n", r.max_stance_slip_m,
              r.first_slip_violation_s, r.fell ? 1 : 0);
  BOOST_TEST(r.max_stance_slip_m > 0.02);
  BOOST_TEST(r.first_slip_violation_s > 0.0);
  BOOST_TEST(!criterion(r, "stance_slip").pass);
}

// ---- options: truth perturbations and the operator's terrain ----

BOOST_AUTO_TEST_CASE(perturbed_model_scales_mass_and_moves_the_com) {
  const model::HyqModel nominal;
  harness::TruthPerturbation p;
  p.mass_scale = 1.05;
  p.com_offset_B = Vec3(0.01, -0.01, 0.005);
  const model::HyqModel truth = harness::perturbed_model(p);
  BOOST_TEST(truth.total_mass() == 1.05 * nominal.total_mass(), boost::test_tools::tolerance(1e-12));
  const model::JointVector q = nominal.parameters().default_pose;
  BOOST_TEST((truth.com(q) - nominal.com(q) - p.com_offset_B).norm() < 1e-12);
  p.mass_scale = 3.0;
  BOOST_CHECK_THROW(harness::perturbed_model(p), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(assumed_terrain_gives_wall_normals_rotated_by_the_error) {
  const model::HyqModel m;
  const double th = 50.0 * kDeg;
  sim::Simulator s(m, sim::Terrain::groove(th));
  harness::RunOptions o;
  o.mu_ctrl = 0.5;
  sw_terrain t = harness::assumed_terrain(s, o);
  BOOST_TEST(t.mu == 0.5);
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    const double side = s.foot_position_W(leg).y() > 0.0 ? 1.0 : -1.0;  // left legs on the y > 0 wall
    const Vec3 n(t.normal_W[k][0], t.normal_W[k][1], t.normal_W[k][2]);
    BOOST_TEST((n - Vec3(0.0, -side * std::sin(th), std::cos(th))).norm() < 1e-12);
  }
  // Steeper by 18°: every wall normal 68° from vertical; roll by 18°: one wall 68°, the other 32°.
  o.normal_error_deg = 18.0;
  t = harness::assumed_terrain(s, o);
  for (int k = 0; k < 4; ++k) BOOST_TEST(std::acos(t.normal_W[k][2]) == 68.0 * kDeg, boost::test_tools::tolerance(1e-9));
  o.normal_error_mode = harness::NormalErrorMode::kRoll;
  t = harness::assumed_terrain(s, o);
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    const double expected = s.foot_position_W(leg).y() > 0.0 ? 68.0 : 32.0;
    BOOST_TEST(std::acos(t.normal_W[k][2]) == expected * kDeg, boost::test_tools::tolerance(1e-9));
  }
}

BOOST_AUTO_TEST_CASE(variant_names_map_to_the_abi_and_the_walk_time_is_the_papers) {
  BOOST_TEST(harness::abi_variant_name("high-gain-pd") == "high_gain_pd");
  BOOST_TEST(harness::abi_variant_name("flat-normals") == "flat_normals");
  BOOST_TEST(harness::abi_variant_name("gravity-comp") == "gravity_compensation");
  BOOST_TEST(harness::abi_variant_name("wbc") == "wbc");
  BOOST_CHECK_THROW(harness::abi_variant_name("fast"), std::invalid_argument);
  // 2.5 m at 2·stepLoff per 44 s cycle: 500 s (SW-HARN-001).
  BOOST_TEST(harness::nominal_walk_time_s(2.5) == 500.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(level_stand_on_the_uphill_slope_keeps_the_base_horizontal) {
  const model::HyqModel m;
  harness::RunOptions o;
  o.terrain = harness::TerrainKind::kSlopeUp;
  o.angle_deg = 15.0;
  sim::Simulator s(m, harness::make_terrain(o));
  BOOST_TEST(harness::reset_stand_level(s) == 0.0);
  BOOST_TEST(std::abs(s.state().quat_WB.w()) == 1.0, boost::test_tools::tolerance(1e-12));
  for (model::Leg leg : model::kAllLegs) BOOST_TEST(s.foot_in_contact(leg));
  // A single 50° plane: no level stand reaches it; the base tilts part-way, and every foot is on the plane.
  o.terrain = harness::TerrainKind::kSlope;
  o.angle_deg = 50.0;
  sim::Simulator steep(m, harness::make_terrain(o));
  const double tilt = harness::reset_stand_level(steep);
  std::printf("50 deg slope: start tilt %.1f deg\n", tilt / kDeg);
  BOOST_TEST(tilt > 0.0);
  BOOST_TEST(tilt < 50.0 * kDeg);
  for (model::Leg leg : model::kAllLegs) BOOST_TEST(steep.foot_in_contact(leg));
}

// SW-HARN-016: grf.bin and plans.csv read back bit for bit what was written (rows once per change), and a truncated
// or foreign file is refused with the file and the byte offset or line.
BOOST_AUTO_TEST_CASE(certificate_logs_round_trip_and_refuse_damage) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("steepwalk-certlog-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string grf = (dir / "grf.bin").string(), plans = (dir / "plans.csv").string();
  sw_grf_record g{};
  g.certified = 1;
  g.num_contacts = 2;
  g.leg[0] = 3;
  g.leg[1] = 1;
  g.leg[2] = g.leg[3] = -1;
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) {
      g.force_W[i][k] = 100.0 * i + k + 1.0 / 3.0;
      g.normal_W[i][k] = k == 2 ? 1.0 : 0.0;
      g.tangent1_W[i][k] = k == 0 ? 1.0 : 0.0;
      g.tangent2_W[i][k] = k == 1 ? 1.0 : 0.0;
    }
  g.mu_row[0] = 0.5;
  g.mu_row[1] = 0.7;
  g.f_max_N[0] = g.f_max_N[1] = 1247.5;
  g.kkt_tolerance = 1e-9;
  {
    harness::GrfLog log(grf);
    log.observe(7, g);
    g.force_W[1][2] = std::nextafter(g.force_W[1][2], 1e9);
    g.certified = 0;
    log.observe(8, g);
    g.f_max_N[1] = 12.0;  // a changed row: written again before tick 9
    log.observe(9, g);
  }
  std::vector<harness::GrfTick> ticks;
  BOOST_TEST(harness::read_grf_log(grf, [&](const harness::GrfTick& t) { ticks.push_back(t); }) == 3u);
  BOOST_REQUIRE(ticks.size() == 3u);
  BOOST_TEST(ticks[0].tick == 7u);
  BOOST_TEST(ticks[0].certified);
  BOOST_TEST(!ticks[1].certified);
  BOOST_TEST(ticks[0].mask == ((1u << 3) | (1u << 1)));
  BOOST_TEST(ticks[0].force_W[3][0] == g.force_W[0][0]);  // contact 0 is leg 3
  BOOST_TEST(ticks[1].force_W[1][2] == g.force_W[1][2]);  // bit for bit
  BOOST_TEST(ticks[0].rows[1].mu_row == 0.7);
  BOOST_TEST(ticks[1].rows[1].f_max_N == 1247.5);
  BOOST_TEST(ticks[2].rows[1].f_max_N == 12.0);
  BOOST_TEST(ticks[2].rows[3].f_max_N == 1247.5);
  // 8 header + 2 row records + 3 ticks + 1 changed row record
  BOOST_TEST(std::filesystem::file_size(grf) == 8u + 3u * (2u + 14u * 8u) + 3u * (7u + 2u * 24u));
  // Truncated: refused, naming the file and the offset.
  std::filesystem::resize_file(grf, std::filesystem::file_size(grf) - 5);
  BOOST_CHECK_EXCEPTION(harness::read_grf_log(grf, [](const harness::GrfTick&) {}), std::invalid_argument,
                        [&](const std::invalid_argument& e) {
                          return std::string(e.what()).find(grf) != std::string::npos &&
                                 std::string(e.what()).find("truncated") != std::string::npos;
                        });
  {
    std::ofstream f(grf, std::ios::binary);
    f << "not a log";
  }
  BOOST_CHECK_THROW(harness::read_grf_log(grf, [](const harness::GrfTick&) {}), std::invalid_argument);

  sw_step_plan p{};
  p.sequence = 4;
  p.swing_leg = 2;
  p.stance_leg[0] = 0;
  p.stance_leg[1] = 1;
  p.stance_leg[2] = 3;
  p.stance_p_W[1][2] = 0.1 + 0.2;  // not a short decimal
  p.com_target_W[0] = 1.0 / 3.0;
  p.triangle_margin_m = 0.09;
  p.region_margin_m = 0.088;
  p.region_valid = 1;
  p.num_region_vertices = 3;
  p.region_vertex_xy[2][1] = -2.0 / 7.0;
  {
    harness::PlanLog log(plans);
    log.observe(1.0, p);
    log.observe(1.001, p);  // same sequence: not written again
    p.sequence = 5;
    log.observe(2.5, p);
  }
  const std::vector<harness::PlanRow> rows = harness::read_plans(plans);
  BOOST_REQUIRE(rows.size() == 2u);
  BOOST_TEST(rows[0].sequence == 4u);
  BOOST_TEST(rows[1].t_s == 2.5);
  BOOST_TEST(rows[0].swing_leg == 2);
  BOOST_TEST(rows[0].stance_leg[2] == 3);
  BOOST_TEST(rows[0].stance_p_W[1][2] == 0.1 + 0.2);
  BOOST_TEST(rows[0].com_target_W[0] == 1.0 / 3.0);
  BOOST_TEST(rows[0].region_valid);
  BOOST_REQUIRE(rows[0].region_xy.size() == 3u);
  BOOST_TEST(rows[0].region_xy[2][1] == -2.0 / 7.0);
  {
    std::ofstream f(plans, std::ios::app);
    f << "6,3.0,zero\n";
  }
  BOOST_CHECK_EXCEPTION(harness::read_plans(plans), std::invalid_argument, [&](const std::invalid_argument& e) {
    return std::string(e.what()).find("line 4") != std::string::npos;
  });
  std::filesystem::remove_all(dir);
}
