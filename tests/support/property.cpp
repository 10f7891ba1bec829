#include "property.hpp"

#include <rapidcheck/detail/Configuration.h>

#include <cstdio>

namespace steepwalk::testing {

void print_rapidcheck_configuration() {
  static bool printed = false;
  if (printed) return;
  printed = true;
  const auto& cfg = rc::detail::configuration();
  std::printf("rapidcheck: seed=%llu max_success=%d max_size=%d (replay: RC_PARAMS=\"seed=%llu\")\n",
              static_cast<unsigned long long>(cfg.testParams.seed), cfg.testParams.maxSuccess, cfg.testParams.maxSize,
              static_cast<unsigned long long>(cfg.testParams.seed));
  std::fflush(stdout);
}

}  // namespace steepwalk::testing
