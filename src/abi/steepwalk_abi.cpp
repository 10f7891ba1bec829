// The C ABI (include/steepwalk/steepwalk.h): marshalling between the plain C types and steepwalk::tick (tick.hpp),
// nothing else. No C++ exception crosses this boundary: sw_create and sw_create_from_yaml catch everything and report
// it in `error`; every other function is noexcept and allocation-free.
#include <steepwalk/steepwalk.h>

#include <steepwalk/tick/tick.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string_view>

namespace tick = steepwalk::tick;
namespace control = steepwalk::control;
namespace gait = steepwalk::gait;

// The C types mirror the tick's: same values, same field order (checked here so that an edit of one breaks the build).
static_assert(static_cast<int>(tick::Status::kInvalidArgument) == SW_ERR_INVALID_ARGUMENT &&
              static_cast<int>(tick::Status::kNotReady) == SW_ERR_NOT_READY &&
              static_cast<int>(tick::Status::kSafeStop) == SW_SAFE_STOP);
static_assert(static_cast<int>(tick::Phase::kSafe) == SW_PHASE_SAFE &&
              static_cast<int>(tick::Phase::kLoad) == SW_PHASE_LOAD);
static_assert(tick::kNumFaultBits == SW_NUM_FAULT_BITS);

struct sw_controller {
  explicit sw_controller(const tick::TickConfig& c) : model(c), data(model) {}
  tick::TickModel model;
  tick::TickData data;
};

namespace {

void write_error(char* error, size_t error_len, const char* message) noexcept {
  if (error != nullptr && error_len > 0) std::snprintf(error, error_len, "%s", message);
}

template <class Load>
sw_controller* create(Load&& load, char* error, size_t error_len) noexcept {
  write_error(error, error_len, "");
  try {
    return new sw_controller(load());
  } catch (const std::exception& e) {
    write_error(error, error_len, e.what());
  } catch (...) {
    write_error(error, error_len, "sw_create: unknown error");
  }
  return nullptr;
}

template <class T, std::size_t N>
void copy(std::array<T, N>& to, const T (&from)[N]) noexcept {
  std::copy(from, from + N, to.begin());
}
template <class T, std::size_t N>
void copy(T (&to)[N], const std::array<T, N>& from) noexcept {
  std::copy(from.begin(), from.end(), to);
}

void copy(double (&to)[3], const Eigen::Vector3d& from) noexcept {
  for (int i = 0; i < 3; ++i) to[i] = from[i];
}

void to_c(const tick::Command& c, sw_command& out) noexcept {
  copy(out.tau_Nm, c.tau_Nm);
  out.status = static_cast<int32_t>(c.status);
  out.phase = static_cast<int32_t>(c.phase);
  out.swing_leg = c.swing_leg;
  out.faults = c.faults;
}

}  // namespace

extern "C" {

int32_t sw_abi_version(void) { return SW_ABI_VERSION; }

sw_controller* sw_create(const char* config_path, char* error, size_t error_len) {
  return create(
      [&] { return config_path == nullptr ? tick::TickConfig{} : tick::TickConfig::from_yaml_file(config_path); },
      error, error_len);
}

sw_controller* sw_create_from_yaml(const char* config_yaml, char* error, size_t error_len) {
  return create([&] { return tick::TickConfig::from_yaml(config_yaml == nullptr ? std::string_view{} : config_yaml); },
                error, error_len);
}

void sw_destroy(sw_controller* c) { delete c; }

int32_t sw_set_terrain(sw_controller* c, const sw_terrain* t) {
  if (c == nullptr) return SW_ERR_INVALID_ARGUMENT;
  tick::Terrain terrain;
  if (t == nullptr) {
    terrain.mu = 0.0;  // rejected and counted as any invalid terrain
  } else {
    for (std::size_t leg = 0; leg < 4; ++leg) copy(terrain.normal_W[leg], t->normal_W[leg]);
    terrain.mu = t->mu;
  }
  return static_cast<int32_t>(tick::set_terrain(c->model, terrain, c->data));
}

int32_t sw_walk(sw_controller* c, double distance_m) {
  return c == nullptr ? SW_ERR_INVALID_ARGUMENT : static_cast<int32_t>(tick::walk(c->model, distance_m, c->data));
}

int32_t sw_step(sw_controller* c, const sw_sensors* s, sw_command* out) {
  if (c == nullptr) {
    if (out != nullptr) {
      *out = sw_command{};  // zero torques: there is no controller to damp with
      out->status = SW_ERR_INVALID_ARGUMENT;
      out->phase = SW_PHASE_SAFE;
      out->swing_leg = -1;
      out->faults = SW_FAULT_INVALID_INPUT;
    }
    return SW_ERR_INVALID_ARGUMENT;
  }
  tick::Command command;
  tick::Status status = tick::Status::kInvalidArgument;
  if (s == nullptr || out == nullptr) {
    status = tick::reject_step(c->model, c->data, command);
  } else {
    tick::Sensors sensors;
    sensors.time_s = s->time_s;
    copy(sensors.q_rad, s->q_rad);
    copy(sensors.qd_rad_s, s->qd_rad_s);
    copy(sensors.tau_Nm, s->tau_Nm);
    copy(sensors.base_quat_wxyz, s->base_quat_wxyz);
    copy(sensors.base_gyro_B, s->base_gyro_B);
    copy(sensors.base_acc_B, s->base_acc_B);
    status = tick::step(c->model, sensors, c->data, command);
  }
  if (out != nullptr) to_c(command, *out);
  return static_cast<int32_t>(status);
}

int32_t sw_get_telemetry(const sw_controller* c, sw_telemetry* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  const tick::Telemetry& t = c->data.telemetry();
  copy(out->base_pos_W, t.base_pos_W);
  copy(out->base_vel_W, t.base_vel_W);
  copy(out->com_des_W, t.com_des_W);
  for (std::size_t leg = 0; leg < 4; ++leg) {
    copy(out->grf_des_W[leg], t.grf_des_W[leg]);
    copy(out->grf_est_W[leg], t.grf_est_W[leg]);
  }
  out->qp_kkt_residual = t.qp_kkt_residual;
  out->qp_status = t.qp_status;
  out->qp_iterations = t.qp_iterations;
  out->distance_walked_m = t.distance_walked_m;
  return SW_OK;
}

int32_t sw_get_telemetry_ext(const sw_controller* c, sw_telemetry_ext* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  const tick::Telemetry& t = c->data.telemetry();
  copy(out->tau_ff_Nm, t.tau_ff_Nm);
  copy(out->tau_pd_Nm, t.tau_pd_Nm);
  copy(out->tau_max_Nm, t.tau_max_Nm);
  copy(out->q_ref_rad, t.q_ref_rad);
  copy(out->contact_est, t.contact_est);
  copy(out->stance, t.stance);
  copy(out->cone_margin_N, t.cone_margin_N);
  copy(out->f_max_N, t.f_max_N);
  copy(out->wrench_des, t.wrench_des);
  out->wrench_residual = t.wrench_residual;
  copy(out->com_est_W, t.com_est_W);
  copy(out->base_rpy_rad, t.base_rpy_rad());
  copy(out->swing_foot_des_W, t.swing_foot_des_W);
  out->time_s = t.time_s;
  return SW_OK;
}

int32_t sw_get_grf_record(const sw_controller* c, sw_grf_record* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  *out = sw_grf_record{};
  const control::WholeBodyController& wbc = c->data.controller();
  const control::GrfOptimizer& grf = wbc.grf_optimizer();
  const control::GrfScene& scene = wbc.grf_scene();
  const control::GrfResult& r = grf.result();
  out->certified = r.certified && !c->data.control_output().fallback ? 1 : 0;
  out->num_contacts = scene.num_contacts;
  for (int i = 0; i < 4; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    out->leg[u] = wbc.grf_scene_leg(i);
    if (i >= scene.num_contacts) continue;
    const control::GrfContact& k = scene.contacts[u];
    copy(out->force_W[u], r.force_W[u]);
    copy(out->normal_W[u], k.normal_W);
    copy(out->tangent1_W[u], grf.t1(i));
    copy(out->tangent2_W[u], grf.t2(i));
    out->mu_row[u] = grf.mu_effective(i);
    out->f_min_N[u] = k.f_min_N;
    out->f_max_N[u] = k.f_max_N;
  }
  out->diamond = grf.settings().friction_pyramid == control::FrictionPyramid::kDiamond ? 1 : 0;
  out->kkt_tolerance = grf.settings().qp_kkt_tolerance;
  out->kkt_residual = r.kkt_residual;
  return SW_OK;
}

int32_t sw_get_step_plan(const sw_controller* c, sw_step_plan* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  *out = sw_step_plan{};
  const gait::StaticWalk& g = c->data.gait();
  const gait::StepPlan& p = g.last_plan();
  out->sequence = g.plan_sequence();
  if (out->sequence == 0) {
    out->swing_leg = -1;
    return SW_OK;
  }
  out->swing_leg = static_cast<int32_t>(p.leg);
  for (std::size_t k = 0; k < 3; ++k) {
    out->stance_leg[k] = p.stance_leg[k];
    copy(out->stance_p_W[k], p.stance_p_W[k]);
  }
  copy(out->com_target_W, Eigen::Vector3d(p.com_target_W.x(), p.com_target_W.y(), p.height));
  out->stability_margin_m = c->model.config().gait.stability_margin_m;
  out->triangle_margin_m = p.triangle_margin_m;
  out->region_margin_m = p.region_margin_m;
  out->region_valid = p.region.valid ? 1 : 0;
  out->num_region_vertices = p.region.num_vertices;
  for (int i = 0; i < p.region.num_vertices && i < 32; ++i) {
    out->region_vertex_xy[i][0] = p.region.vertex[static_cast<std::size_t>(i)].x();
    out->region_vertex_xy[i][1] = p.region.vertex[static_cast<std::size_t>(i)].y();
  }
  return SW_OK;
}

int32_t sw_get_counters(const sw_controller* c, sw_counters* out) {
  if (c == nullptr || out == nullptr) return SW_ERR_INVALID_ARGUMENT;
  const tick::Counters& k = c->data.counters();
  out->steps = k.steps;
  out->status_ok = k.status_ok;
  out->status_degraded = k.status_degraded;
  out->status_safe_stop = k.status_safe_stop;
  out->status_invalid_argument = k.status_invalid_argument;
  out->status_not_ready = k.status_not_ready;
  out->qp_solves = k.qp_solves;
  out->qp_fallbacks = k.qp_fallbacks;
  out->terrain_rejected = k.terrain_rejected;
  copy(out->fault_ticks, k.fault_ticks);
  return SW_OK;
}

int32_t sw_estop(sw_controller* c) {
  return c == nullptr ? SW_ERR_INVALID_ARGUMENT : static_cast<int32_t>(tick::estop(c->model, c->data));
}

int32_t sw_clear_faults(sw_controller* c) {
  return c == nullptr ? SW_ERR_INVALID_ARGUMENT : static_cast<int32_t>(tick::clear_faults(c->model, c->data));
}

const char* sw_status_name(int32_t status) {
  switch (status) {
    case SW_OK:
    case SW_DEGRADED:
    case SW_SAFE_STOP:
    case SW_ERR_INVALID_ARGUMENT:
    case SW_ERR_NOT_READY:
      return tick::status_name(static_cast<tick::Status>(status));
    default:
      return "unknown";
  }
}

const char* sw_phase_name(int32_t phase) {
  if (phase < SW_PHASE_STAND || phase > SW_PHASE_SAFE) return "unknown";
  return tick::phase_name(static_cast<tick::Phase>(phase));
}

const char* sw_fault_name(uint32_t bit) {
  static const char* const kNames[SW_NUM_FAULT_BITS] = {
      "sensor_nonfinite", "sensor_range", "sensor_time",    "joint_limit", "attitude",  "torque_saturation", "qp",
      "wrench_residual",  "foot_slip",    "contact_loss",   "no_ground",   "damping",   "latched",           "estop",
      "invalid_input",    "not_ready",    "torque_clamped", "halt",        "reference", "no_stance"};
  for (int k = 0; k < SW_NUM_FAULT_BITS; ++k)
    if (bit == (1u << k)) return kNames[k];
  return "unknown";
}

}  // extern "C"
