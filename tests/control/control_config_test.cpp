// ControllerConfig: Table 1 defaults and validation messages that name key, value and range (the YAML loader of every
// section is the tick's: tests/tick/tick_config_test.cpp).
#define BOOST_TEST_MODULE control_config
#include <boost/test/unit_test.hpp>

#include <steepwalk/control/config.hpp>
#include <steepwalk/control/whole_body_controller.hpp>

#include "hyq.hpp"

#include <cmath>
#include <string>

namespace {

using steepwalk::control::ControllerConfig;
using steepwalk::control::FrictionPyramid;
using steepwalk::control::Regularization;

// The message of the std::invalid_argument thrown by f, or "" if none.
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(defaults_are_table_1) {
  const ControllerConfig c;
  BOOST_TEST(c.mu == 0.5);
  BOOST_TEST((c.kp_com == steepwalk::control::Vec3(1e3, 1e3, 500)));
  BOOST_TEST((c.kd_com == steepwalk::control::Vec3(200, 200, 0)));
  BOOST_TEST((c.kp_base == steepwalk::control::Vec3(1e3, 1e3, 1e3)));
  BOOST_TEST((c.kd_base == steepwalk::control::Vec3(200, 200, 200)));
  BOOST_TEST(c.k_swing == 300.0);
  BOOST_TEST(c.d_swing == 6.0);
  const double sw[6] = {5, 5, 10, 10, 10, 10};
  for (int i = 0; i < 6; ++i) BOOST_TEST(c.wrench_weights[i] == sw[i]);
  BOOST_TEST((c.torque_weights == steepwalk::control::Vec3(5e-3, 50e-3, 2e-3)));
  BOOST_TEST(c.alpha == 0.01);
  BOOST_TEST(c.f_min_N == 0.0);
  BOOST_TEST(c.f_max_mass_multiple == 10.0);
  BOOST_TEST((c.regularization == Regularization::kTorqueMin));
  BOOST_TEST((c.friction_pyramid == FrictionPyramid::kCircumscribed));
  BOOST_TEST(c.walk_tangent_weight == 0.005);  // config.hpp: the −18° walk passes from 0.002 on
  BOOST_TEST(c.torque_limit_constraints);  // the tested configuration (the paper: the cost only, preset paper)
  BOOST_TEST(c.control_rate_hz == 1000.0);
  BOOST_TEST(c.wbc_rate_hz == 1000.0);
  BOOST_CHECK_NO_THROW(c.validate());
  // f_max = 10·m and the CoM/inertia defaults come from the model at the stand pose.
  const steepwalk::control::WholeBodyController wbc(c, steepwalk::test::hyq());
  BOOST_TEST(wbc.default_f_max_N() == 10.0 * wbc.model().total_mass());
  BOOST_TEST((wbc.com_offset_B() - wbc.model().com(wbc.model().parameters().default_pose)).norm() == 0.0);
  BOOST_TEST((wbc.inertia_B() - wbc.model().composite_inertia(wbc.model().parameters().default_pose)).norm() == 0.0);
}

// Each out-of-range value names the key, the value (shortest round-trip form) and the allowed range.
BOOST_AUTO_TEST_CASE(out_of_range_values_are_named) {
  struct Case {
    void (*set)(ControllerConfig&);
    const char* message;
  };
  const Case cases[] = {
      {[](ControllerConfig& c) { c.mu = 0.0; }, "ControllerConfig: mu = 0 is out of range; allowed: (0, inf)"},
      {[](ControllerConfig& c) { c.kp_com[2] = 0.0; }, "ControllerConfig: kp_com[2] = 0 is out of range; allowed: (0, inf)"},
      {[](ControllerConfig& c) { c.kd_base[2] = std::nan(""); },
       "ControllerConfig: kd_base[2] = nan is out of range; allowed: [0, inf)"},
      {[](ControllerConfig& c) { c.qp_kkt_tolerance = 0.1; },
       "ControllerConfig: qp_kkt_tolerance = 0.1 is out of range; allowed: (0, 0.001]"},
      {[](ControllerConfig& c) { c.qp_kkt_tolerance = 0.0; },
       "ControllerConfig: qp_kkt_tolerance = 0 is out of range; allowed: (0, 0.001]"},
      {[](ControllerConfig& c) { c.torque_slew_limit_Nm_per_s = 0.0; },
       "ControllerConfig: torque_slew_limit_Nm_per_s = 0 is out of range; allowed: (0, inf]"},
      {[](ControllerConfig& c) { c.max_fallback_ticks = 0; },
       "ControllerConfig: max_fallback_ticks = 0 is out of range; allowed: integers in [1, 1000000]"},
      {[](ControllerConfig& c) { c.wbc_rate_hz = 2000.0; },
       "ControllerConfig: wbc_rate_hz = 2000 is out of range; allowed: [1, 1000]"},
      {[](ControllerConfig& c) { c.com_offset_B = steepwalk::control::Vec3(0, 0, 5); },
       "ControllerConfig: com_offset_B[2] = 5 is out of range; allowed: [-1, 1]"},
      {[](ControllerConfig& c) { c.regularization = static_cast<Regularization>(9); },
       "ControllerConfig: regularization = 9 is out of range; allowed: force_norm, torque_min, normal_alignment"},
      {[](ControllerConfig& c) {
         steepwalk::control::Mat3 I = steepwalk::control::Vec3(4, 10, 12).asDiagonal();
         I(0, 1) = 1.0;
         c.inertia_B = I;
       },
       "ControllerConfig: inertia_B[0][1] = 1 is out of range; allowed: a symmetric matrix (inertia_B[1][0] = 0)"},
  };
  for (const Case& k : cases) {
    ControllerConfig c;
    k.set(c);
    BOOST_TEST(message_of([&] { c.validate(); }) == k.message);
  }
}
