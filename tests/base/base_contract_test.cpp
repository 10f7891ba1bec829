// The contract idiom of the core (SW-BASE-001): one number format (the shortest decimal that reads back to the same
// double) and one message shape, "<who>: <key> = <value> is out of range; allowed: <range>".
#define BOOST_TEST_MODULE base_contract
#include <boost/test/unit_test.hpp>

#include <steepwalk/base/contract.hpp>

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace base = steepwalk::base;

namespace {

std::string message_of(void (*f)()) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(numbers_are_the_shortest_round_trip_decimal) {
  // The three formats the messages used to mix: 17 digits printed 0.6 as 0.59999999999999998, ostream's default
  // 6 digits lost 0.1234567, std::to_string printed 1e-9 as 0.000000.
  BOOST_TEST(base::format_number(0.6) == "0.6");
  BOOST_TEST(base::format_number(0.1234567) == "0.1234567");
  BOOST_TEST(base::format_number(1e-9) == "1e-09");
  BOOST_TEST(base::format_number(1e6) == "1e+06");
  BOOST_TEST(base::format_number(10000.0) == "10000");
  BOOST_TEST(base::format_number(150.0) == "150");
  BOOST_TEST(base::format_number(-0.5) == "-0.5");
  BOOST_TEST(base::format_number(std::numbers::pi) == "3.141592653589793");
  BOOST_TEST(base::format_number(std::numeric_limits<double>::quiet_NaN()) == "nan");
  BOOST_TEST(base::format_number(std::numeric_limits<double>::infinity()) == "inf");
  BOOST_TEST(base::format_number(-std::numeric_limits<double>::infinity()) == "-inf");
  BOOST_TEST(base::format_number(42) == "42");
  BOOST_TEST(base::format_number(-7LL) == "-7");
  // Round trip: every printed finite number reads back to the same double.
  for (const double v : {0.1, 1.0 / 3.0, 2.0 / 3.0e-300, 6.02214076e23, 5e-324, 1.7976931348623157e308}) {
    const std::string s = base::format_number(v);
    double back = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    BOOST_TEST(back == v, s);
  }
}

BOOST_AUTO_TEST_CASE(ranges_render_and_contain_as_stated) {
  BOOST_TEST(base::kPositive.str() == "(0, inf)");
  BOOST_TEST(base::kNonNegative.str() == "[0, inf)");
  BOOST_TEST(base::kPositiveOrInf.str() == "(0, inf]");
  BOOST_TEST(base::Range::open_closed(0.0, 1e-3).str() == "(0, 0.001]");
  BOOST_TEST(base::Range::closed(0.1, 5.0).str() == "[0.1, 5]");
  BOOST_TEST(!base::kPositive.contains(0.0));
  BOOST_TEST(base::kNonNegative.contains(0.0));
  BOOST_TEST(!base::kPositive.contains(std::numeric_limits<double>::infinity()));
  BOOST_TEST(base::kPositiveOrInf.contains(std::numeric_limits<double>::infinity()));
  BOOST_TEST(!base::kFinite.contains(std::numeric_limits<double>::quiet_NaN()));
  BOOST_TEST(!base::Range::closed(-1.0, 1.0).contains(std::numeric_limits<double>::quiet_NaN()));
}

BOOST_AUTO_TEST_CASE(messages_name_who_key_value_and_what_was_allowed) {
  BOOST_TEST(message_of([] { base::require_in("ControllerConfig", "alpha", 0.0, base::kPositive); }) ==
             "ControllerConfig: alpha = 0 is out of range; allowed: (0, inf)");
  BOOST_TEST(message_of([] { base::require_in("X", base::indexed("kp_com", 2), -1e-9, base::kNonNegative); }) ==
             "X: kp_com[2] = -1e-09 is out of range; allowed: [0, inf)");
  BOOST_TEST(message_of([] { base::require_in("X", "ticks", 0, 1, 1000000); }) ==
             "X: ticks = 0 is out of range; allowed: integers in [1, 1000000]");
  BOOST_TEST(message_of([] { base::require_in("X", "mu", std::nan(""), base::kPositive); }) ==
             "X: mu = nan is out of range; allowed: (0, inf)");
  BOOST_TEST(message_of([] { base::fail("HyqModel", base::indexed("inertia", 2, 1), "nan", "is not finite"); }) ==
             "HyqModel: inertia[2][1] = nan is not finite");
  // Values inside the range pass without a message.
  BOOST_TEST(message_of([] { base::require_in("X", "alpha", 0.01, base::kPositive); }).empty());
  BOOST_TEST(message_of([] { base::require_in("X", "ticks", 1, 1, 1); }).empty());
}
