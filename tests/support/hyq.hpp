// The sourced HyQ model and the default configurations, built once per test executable, for the modules that hold
// references to a model and a configuration (they must outlive the module; a temporary does not compile).
#pragma once

#include <steepwalk/model/hyq_model.hpp>

namespace steepwalk::test {

/// HyQ's model from ModelParameters::hyq() (shared/hyq/hyq_model.yaml).
inline const model::HyqModel& hyq() {
  static const model::HyqModel m;
  return m;
}

/// A default-constructed configuration of type C with static lifetime (validated by the caller's module tests).
template <class C>
const C& default_config() {
  static const C c{};
  return c;
}

}  // namespace steepwalk::test
