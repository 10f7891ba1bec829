// check(), clear() and reset() are noexcept and allocate nothing (AllocationGuard: operator new everywhere, malloc
// in non-sanitizer builds, Eigen's runtime check), over a run that visits every condition and level.
#define BOOST_TEST_MODULE safety_allocation
#include <boost/test/unit_test.hpp>

#include "alloc_guard.hpp"
#include "safety_test_support.hpp"

#include <limits>
#include <type_traits>

namespace {
using namespace steepwalk::safety;
using steepwalk::safety::test::Rig;
}  // namespace

static_assert(noexcept(std::declval<SafetyMonitor&>().check(std::declval<const SafetyInput&>())));
static_assert(noexcept(std::declval<SafetyMonitor&>().clear()));
static_assert(noexcept(std::declval<SafetyMonitor&>().reset()));
static_assert(noexcept(level_name(Level::kContinue)));

BOOST_AUTO_TEST_CASE(check_allocates_nothing) {
  SafetyConfig config;
  config.recover_ticks = 20;
  config.sensor_fault_ticks_to_latch = 10;
  Rig rig(config);
  rig.run(5);  // warm-up outside the guard
  std::array<std::uint64_t, kNumLevels> seen{};
  steepwalk::testing::AllocationGuard guard;
  for (int k = 0; k < 20000; ++k) {
    const int phase = (k / 100) % 10;
    rig.frame.qd[3] = phase == 1 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    rig.frame.controller_faults = phase == 2 ? SW_FAULT_QP | SW_FAULT_TORQUE_CLAMPED : 0u;
    rig.frame.saturated[0] = phase == 3;
    rig.frame.slip[1] = phase == 4 ? 1.0 : 0.0;
    rig.frame.contact_est[2] = phase != 5;
    rig.frame.no_ground = phase == 6 && k % 100 == 0;
    rig.frame.estop = phase == 7 && k % 100 == 0;
    rig.frame.set_rpy(phase == 8 ? 1.0 : 0.0, 0.0, 0.0);
    rig.frame.q[6] = rig.model.parameters().default_pose[6] + (phase == 9 ? 2.0 : 0.0);  // range fault
    const SafetyDecision d = rig.tick();
    ++seen[static_cast<std::size_t>(d.level)];
    if (k % 100 == 99) (void)rig.monitor.clear();
    if (k == 15000) rig.monitor.reset();
  }
  const steepwalk::testing::AllocationCounts counts = guard.stop();
  BOOST_TEST_MESSAGE("malloc interposed: " << steepwalk::testing::malloc_is_interposed());
  BOOST_TEST(counts.total() == 0u);
  for (const std::uint64_t n : seen) BOOST_TEST(n > 0u);  // every level was visited under the guard
}
