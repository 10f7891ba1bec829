// RapidCheck helpers. Every property test states its seed and case count: ctest sets RC_PARAMS (seed and
// max_success) for each property executable, and print_rapidcheck_configuration() echoes the configuration that
// RapidCheck actually uses, so a failure can be replayed with RC_PARAMS="seed=<seed>".
#pragma once

#include <rapidcheck.h>
#include <rapidcheck/boost_test.h>

namespace steepwalk::testing {

/// Prints "rapidcheck: seed=<s> max_success=<n> max_size=<k>" to stdout once per process; call it from each
/// property (cheap after the first call).
void print_rapidcheck_configuration();

}  // namespace steepwalk::testing
