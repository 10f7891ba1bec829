// The C ABI (include/steepwalk/steepwalk.h): thin extern "C" wrappers around steepwalk::abi::Controller. No C++
// exception crosses this boundary: sw_create catches everything and reports it in `error`; every other function
// is noexcept.
#include <steepwalk/steepwalk.h>

#include "abi_config.hpp"
#include "controller.hpp"

#include <cstdio>
#include <exception>
#include <new>

struct sw_controller {
  explicit sw_controller(const steepwalk::abi::AbiConfig& c) : impl(c) {}
  steepwalk::abi::Controller impl;
};

namespace {

void write_error(char* error, size_t error_len, const char* message) noexcept {
  if (error != nullptr && error_len > 0) std::snprintf(error, error_len, "%s", message);
}

}  // namespace

extern "C" {

int32_t sw_abi_version(void) { return SW_ABI_VERSION; }

sw_controller* sw_create(const char* config_path, char* error, size_t error_len) {
  write_error(error, error_len, "");
  try {
    const steepwalk::abi::AbiConfig config = config_path == nullptr
                                                 ? steepwalk::abi::AbiConfig{}
                                                 : steepwalk::abi::AbiConfig::from_yaml_file(config_path);
    return new sw_controller(config);
  } catch (const std::exception& e) {
    write_error(error, error_len, e.what());
  } catch (...) {
    write_error(error, error_len, "sw_create: unknown error");
  }
  return nullptr;
}

void sw_destroy(sw_controller* c) { delete c; }

int32_t sw_set_terrain(sw_controller* c, const sw_terrain* t) {
  return c == nullptr ? SW_ERR_INVALID_ARGUMENT : c->impl.set_terrain(t);
}

int32_t sw_walk(sw_controller* c, double distance_m) {
  return c == nullptr ? SW_ERR_INVALID_ARGUMENT : c->impl.walk(distance_m);
}

int32_t sw_step(sw_controller* c, const sw_sensors* s, sw_command* out) {
  if (c != nullptr) return c->impl.step(s, out);
  if (out != nullptr) {
    *out = sw_command{};  // zero torques: there is no controller to damp with
    out->status = SW_ERR_INVALID_ARGUMENT;
    out->phase = SW_PHASE_SAFE;
    out->swing_leg = -1;
    out->faults = SW_FAULT_INVALID_INPUT;
  }
  return SW_ERR_INVALID_ARGUMENT;
}

int32_t sw_get_telemetry(const sw_controller* c, sw_telemetry* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  c->impl.telemetry(*out);
  return SW_OK;
}

int32_t sw_get_telemetry_ext(const sw_controller* c, sw_telemetry_ext* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  c->impl.telemetry_ext(*out);
  return SW_OK;
}

int32_t sw_get_counters(const sw_controller* c, sw_counters* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  c->impl.counters(*out);
  return SW_OK;
}

int32_t sw_estop(sw_controller* c) { return c == nullptr ? SW_ERR_INVALID_ARGUMENT : c->impl.estop(); }

int32_t sw_clear_faults(sw_controller* c) { return c == nullptr ? SW_ERR_INVALID_ARGUMENT : c->impl.clear_faults(); }

const char* sw_status_name(int32_t status) {
  switch (status) {
    case SW_OK:
      return "ok";
    case SW_DEGRADED:
      return "degraded";
    case SW_SAFE_STOP:
      return "safe_stop";
    case SW_ERR_INVALID_ARGUMENT:
      return "invalid_argument";
    case SW_ERR_NOT_READY:
      return "not_ready";
    default:
      return "unknown";
  }
}

const char* sw_phase_name(int32_t phase) {
  switch (phase) {
    case SW_PHASE_STAND:
      return "stand";
    case SW_PHASE_MOVE_COM:
      return "move_com";
    case SW_PHASE_UNLOAD:
      return "unload";
    case SW_PHASE_SWING:
      return "swing";
    case SW_PHASE_LOAD:
      return "load";
    case SW_PHASE_SAFE:
      return "safe";
    default:
      return "unknown";
  }
}

const char* sw_fault_name(uint32_t bit) {
  static const char* const kNames[SW_NUM_FAULT_BITS] = {
      "sensor_nonfinite", "sensor_range",     "sensor_time",  "joint_limit",    "attitude",
      "torque_saturation", "qp",              "wrench_residual", "foot_slip",   "contact_loss",
      "no_ground",         "damping",         "latched",      "estop",          "invalid_input",
      "not_ready",         "torque_clamped",  "halt",         "reference",      "no_stance"};
  for (int k = 0; k < SW_NUM_FAULT_BITS; ++k)
    if (bit == (1u << k)) return kNames[k];
  return "unknown";
}

}  // extern "C"
