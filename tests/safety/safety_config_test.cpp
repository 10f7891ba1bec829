// SafetyConfig validation: every key rejects values outside its range (and NaN) with a message naming the key,
// the value and the allowed range (the tick validates the configuration once: tests/tick).
#define BOOST_TEST_MODULE safety_config
#include <boost/test/unit_test.hpp>

#include <steepwalk/safety/safety_monitor.hpp>

#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using steepwalk::safety::SafetyConfig;
using steepwalk::safety::SafetyMonitor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string message_of(const SafetyConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A bad value and how the message must print it: the shortest decimal that reads back to it (base/contract.hpp).
struct BadValue {
  double value;
  std::string text;
};
struct DoubleKey {
  std::string key;
  double SafetyConfig::*member;
  std::vector<BadValue> bad;
  std::string allowed;
};
struct IntKey {
  std::string key;
  int SafetyConfig::*member;
  std::vector<int> bad;
  std::string allowed;
};

}  // namespace

BOOST_AUTO_TEST_CASE(defaults_are_valid) {
  BOOST_TEST(message_of(SafetyConfig{}).empty());
  const SafetyConfig c;
  BOOST_TEST(c.max_roll_pitch_rad == 30.0 * 3.14159265358979323846 / 180.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(c.joint_limit_margin_rad == 0.05);
  BOOST_TEST(c.max_sensor_gap_s == 0.01);
  BOOST_TEST(c.sensor_fault_ticks_to_latch == 100);
  BOOST_TEST(c.recover_ticks == 500);
}

BOOST_AUTO_TEST_CASE(every_double_key_names_key_value_and_range) {
  const std::vector<DoubleKey> keys = {
      {"max_roll_pitch_rad",
       &SafetyConfig::max_roll_pitch_rad,
       {{0.0, "0"}, {-0.1, "-0.1"}, {1.6, "1.6"}, {kNaN, "nan"}},
       "(0, 1.5707963267948966)"},
      {"joint_limit_margin_rad",
       &SafetyConfig::joint_limit_margin_rad,
       {{-0.01, "-0.01"}, {0.51, "0.51"}, {kNaN, "nan"}},
       "[0, 0.5]"},
      {"max_joint_speed_rad_s",
       &SafetyConfig::max_joint_speed_rad_s,
       {{0.0, "0"}, {1001.0, "1001"}, {kNaN, "nan"}},
       "(0, 1000]"},
      {"max_joint_torque_Nm",
       &SafetyConfig::max_joint_torque_Nm,
       {{0.0, "0"}, {2e4, "20000"}, {kNaN, "nan"}},
       "(0, 10000]"},
      {"max_gyro_rad_s", &SafetyConfig::max_gyro_rad_s, {{-1.0, "-1"}, {1e4, "10000"}, {kNaN, "nan"}}, "(0, 1000]"},
      {"max_acc_m_s2", &SafetyConfig::max_acc_m_s2, {{0.0, "0"}, {1e5, "1e+05"}, {kNaN, "nan"}}, "(0, 10000]"},
      {"quat_norm_tolerance",
       &SafetyConfig::quat_norm_tolerance,
       {{0.0, "0"}, {0.6, "0.6"}, {kNaN, "nan"}},
       "(0, 0.5]"},
      {"max_sensor_gap_s", &SafetyConfig::max_sensor_gap_s, {{0.0, "0"}, {2.0, "2"}, {kNaN, "nan"}}, "(0, 1]"},
      {"saturation_time_s", &SafetyConfig::saturation_time_s, {{0.0, "0"}, {61.0, "61"}, {kNaN, "nan"}}, "(0, 60]"},
      {"slip_speed_m_s", &SafetyConfig::slip_speed_m_s, {{0.0, "0"}, {11.0, "11"}, {kNaN, "nan"}}, "(0, 10]"},
      {"slip_time_s", &SafetyConfig::slip_time_s, {{0.0, "0"}, {11.0, "11"}, {kNaN, "nan"}}, "(0, 10]"},
      {"contact_loss_time_s",
       &SafetyConfig::contact_loss_time_s,
       {{-0.001, "-0.001"}, {11.0, "11"}, {kNaN, "nan"}},
       "[0, 10]"},
  };
  for (const DoubleKey& k : keys) {
    for (const BadValue& v : k.bad) {
      SafetyConfig c;
      c.*k.member = v.value;
      const std::string expected =
          "SafetyConfig: " + k.key + " = " + v.text + " is out of range; allowed: " + k.allowed;
      BOOST_TEST(message_of(c) == expected);
    }
  }
}

BOOST_AUTO_TEST_CASE(integer_keys) {
  const std::vector<IntKey> keys = {
      {"sensor_fault_ticks_to_latch",
       &SafetyConfig::sensor_fault_ticks_to_latch,
       {0, -5, 1000001},
       "integers in [1, 1000000]"},
      {"recover_ticks", &SafetyConfig::recover_ticks, {0, -1, 2000000}, "integers in [1, 1000000]"},
  };
  for (const IntKey& k : keys) {
    for (const int v : k.bad) {
      SafetyConfig c;
      c.*k.member = v;
      BOOST_TEST(message_of(c) ==
                 "SafetyConfig: " + k.key + " = " + std::to_string(v) + " is out of range; allowed: " + k.allowed);
    }
  }
}

BOOST_AUTO_TEST_CASE(sensor_slack_must_exceed_twice_the_margin) {
  SafetyConfig c;
  c.joint_limit_margin_rad = 0.3;  // 2 · margin = 0.6 > the default slack 0.5
  BOOST_TEST(message_of(c) ==
             "SafetyConfig: joint_sensor_slack_rad = 0.5 is out of range; allowed: (2 * joint_limit_margin_rad = "
             "0.6, 3.141592653589793]");
  c.joint_sensor_slack_rad = 0.61;
  BOOST_TEST(message_of(c).empty());
  c.joint_sensor_slack_rad = kNaN;
  BOOST_TEST(message_of(c).find("joint_sensor_slack_rad = nan") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(boundaries_that_are_allowed) {
  SafetyConfig c;
  c.joint_limit_margin_rad = 0.0;
  c.contact_loss_time_s = 0.0;
  c.recover_ticks = 1;
  c.sensor_fault_ticks_to_latch = 1;
  c.max_sensor_gap_s = 1.0;
  BOOST_TEST(message_of(c).empty());
}
