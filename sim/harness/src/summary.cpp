#include "steepwalk/harness/summary.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace steepwalk::harness {
namespace {

constexpr const char* kLegNames[kNumLegs] = {"LF", "RF", "LH", "RH"};
constexpr const char* kJointNames[3] = {"HAA", "HFE", "KFE"};

std::string joint_name(int i) { return std::string(kLegNames[i / 3]) + "_" + kJointNames[i % 3]; }

// A minimal JSON writer: objects and arrays with commas handled, strings escaped, non-finite numbers as null.
class Json {
 public:
  void begin_object(const char* key = nullptr) { open(key, '{'); }
  void end_object() { close('}'); }
  void begin_array(const char* key = nullptr) { open(key, '['); }
  void end_array() { close(']'); }
  void number(const char* key, double v) {
    prefix(key);
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out_ += buf;
  }
  void integer(const char* key, long long v) {
    prefix(key);
    out_ += std::to_string(v);
  }
  void boolean(const char* key, bool v) {
    prefix(key);
    out_ += v ? "true" : "false";
  }
  void string(const char* key, const std::string& v) {
    prefix(key);
    quoted(v);
  }
  void number(const std::string& key, double v) { number(key.c_str(), v); }
  void integer(const std::string& key, long long v) { integer(key.c_str(), v); }
  [[nodiscard]] const std::string& text() const { return out_; }

 private:
  void quoted(const std::string& s) {
    out_ += '"';
    for (const char c : s) {
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\t':
          out_ += "\\t";
          break;
        case '\r':
          out_ += "\\r";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            out_ += buf;
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
  }
  void prefix(const char* key) {
    if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
      out_ += '\n';
      out_.append(2 * first_.size(), ' ');
    }
    if (key != nullptr) {
      quoted(key);
      out_ += ": ";
    }
  }
  void open(const char* key, char bracket) {
    prefix(key);
    out_ += bracket;
    first_.push_back(true);
  }
  void close(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) {
      out_ += '\n';
      out_.append(2 * first_.size(), ' ');
    }
    out_ += bracket;
  }

  std::string out_;
  std::vector<bool> first_;
};

void per_foot(Json& j, const char* key, const std::array<double, kNumLegs>& v) {
  j.begin_object(key);
  for (int k = 0; k < kNumLegs; ++k) j.number(kLegNames[k], v[k]);
  j.end_object();
}

void vec3(Json& j, const char* key, const Vec3& v) {
  j.begin_array(key);
  for (int i = 0; i < 3; ++i) j.number(nullptr, v[i]);
  j.end_array();
}

const char* status_name(int s) {
  switch (s) {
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

const char* phase_name(int p) {
  static constexpr const char* kNames[] = {"stand", "move_com", "unload", "swing", "load", "safe"};
  return p >= 0 && p <= 5 ? kNames[p] : "unknown";
}

const char* qp_status_name(int s) {
  static constexpr const char* kNames[] = {"solved",    "solved_inaccurate", "primal_infeasible", "unbounded",
                                           "nonconvex", "max_iterations",    "invalid_input"};
  return s >= 0 && s <= 6 ? kNames[s] : "unknown";
}

// ---- the sections of summary.json, in document order (docs/groove.md documents every key) ----

// The verdict and the headline numbers of the ground truth.
void headline(Json& j, const RunResult& r) {
  const JudgeReport& g = r.judge;
  j.boolean("pass", r.pass);
  j.string("end_reason", r.end_reason);
  j.number("distance_m", g.distance_m);
  j.number("distance_com_m", g.com_distance_m);
  j.number("distance_est_m", r.distance_est_m);
  j.number("distance_target_m", r.options.distance_m);
  j.number("max_stance_slip_m", g.max_stance_slip_m);
  per_foot(j, "slip_per_foot_m", g.max_slip_per_foot_m);
  j.begin_object("stances_per_foot");
  for (int k = 0; k < kNumLegs; ++k) j.integer(kLegNames[k], g.stances_per_foot[k]);
  j.end_object();
  j.number("first_slip_violation_s", g.first_slip_violation_s);
  j.boolean("fell", g.fell);
  j.number("fall_time_s", g.fall_time_s);
  j.string("fall_reason", g.fall_reason);
  j.number("max_abs_roll_deg", g.max_abs_roll_deg);
  j.number("max_abs_pitch_deg", g.max_abs_pitch_deg);
  j.number("max_base_drop_m", g.max_base_drop_m);
  j.boolean("link_contact", g.link_contact);
  j.number("first_link_contact_s", g.first_link_contact_s);
  j.integer("link_contact_ticks", g.link_contact_ticks);
  j.begin_array("link_contact_spheres");
  for (const std::string& n : g.link_contact_names) j.string(nullptr, n);
  j.end_array();
  j.number("min_cone_margin_N", g.min_cone_margin_N);
  j.number("min_cone_margin_time_s", g.min_cone_margin_time_s);
  j.string("min_cone_margin_leg", g.min_cone_margin_leg >= 0 ? kLegNames[g.min_cone_margin_leg] : "");
  j.number("min_cone_margin_des_N", g.min_cone_margin_des_N);
  j.number("min_cone_margin_des_time_s", g.min_cone_margin_des_time_s);
  j.string("min_cone_margin_des_leg", g.min_cone_margin_des_leg >= 0 ? kLegNames[g.min_cone_margin_des_leg] : "");
  j.number("feedback_ratio", g.feedback_ratio);
  j.number("realtime_factor", r.realtime_factor);
  j.number("wall_s", r.wall_s);
  j.number("sim_s", r.sim_s);
  j.boolean("safe_stop", g.safe_stop);
  j.number("first_safe_stop_s", g.first_safe_stop_s);
  j.number("ok_fraction", g.ok_fraction);
}

void criteria(Json& j, const JudgeReport& g) {
  j.begin_array("criteria");
  for (const Criterion& c : g.criteria) {
    j.begin_object();
    j.string("name", c.name);
    j.number("value", c.value);
    j.string("relation", c.relation);
    j.number("threshold", c.threshold);
    j.boolean("pass", c.pass);
    j.string("detail", c.detail);
    j.end_object();
  }
  j.end_array();
}

void statuses(Json& j, const JudgeReport& g) {
  j.begin_object("statuses");
  j.integer("ticks", g.ticks);
  j.integer("ok", g.status_ok);
  j.integer("degraded", g.status_degraded);
  j.integer("safe_stop", g.status_safe_stop);
  j.integer("not_ready", g.status_not_ready);
  j.integer("invalid", g.status_invalid);
  j.end_object();
  j.begin_object("phase_ticks");
  for (const auto& [p, n] : g.phase_ticks) j.integer(phase_name(p), n);
  j.end_object();
}

void qp(Json& j, const RunResult& r) {
  const JudgeReport& g = r.judge;
  j.begin_object("qp");
  j.integer("samples", g.qp_samples);
  j.integer("uncertified", g.qp_uncertified);
  j.begin_object("status_counts");
  for (const auto& [s, n] : g.qp_status_counts) j.integer(qp_status_name(s), n);
  j.end_object();
  j.number("iterations_mean", g.qp_iterations_mean);
  j.integer("iterations_max", g.qp_iterations_max);
  j.number("kkt_max", g.qp_kkt_max);
  j.number("wrench_residual_mean", g.wrench_residual_mean);
  j.number("wrench_residual_max", g.wrench_residual_max);
  j.begin_object("tick_time_us");  // sw_step as a whole (state estimation, QP, torques), timed outside the call
  j.integer("samples", g.tick_time.samples);
  j.number("mean", g.tick_time.mean_us);
  j.number("p50", g.tick_time.p50_us);
  j.number("p99", g.tick_time.p99_us);
  j.number("max", g.tick_time.max_us);
  j.integer("max_tick", g.tick_time.max_tick);
  j.number("max_time_s", g.tick_time.max_time_s);
  j.end_object();
  if (r.have_counters) {
    j.integer("solves", static_cast<long long>(r.counters.qp_solves));
    j.integer("fallbacks", static_cast<long long>(r.counters.qp_fallbacks));
  }
  j.end_object();
}

// Fault ticks: from the per-tick sw_command.faults; the ABI's own counters next to them when available.
void faults_and_counters(Json& j, const RunResult& r) {
  const JudgeReport& g = r.judge;
  j.begin_object("saturation_s");
  for (int i = 0; i < kNumJoints; ++i) j.number(joint_name(i), g.saturation_s[i]);
  j.end_object();
  const auto bit_name = [&r](int b) {
    const std::string& name = r.fault_names[static_cast<std::size_t>(b)];
    return name.empty() ? "bit" + std::to_string(b) : name;
  };
  j.begin_object("faults");
  for (int b = 0; b < SW_NUM_FAULT_BITS; ++b) j.integer(bit_name(b), g.fault_ticks[static_cast<std::size_t>(b)]);
  j.end_object();
  if (!r.have_counters) return;
  const sw_counters& k = r.counters;
  j.begin_object("counters");
  j.integer("steps", static_cast<long long>(k.steps));
  j.integer("status_ok", static_cast<long long>(k.status_ok));
  j.integer("status_degraded", static_cast<long long>(k.status_degraded));
  j.integer("status_safe_stop", static_cast<long long>(k.status_safe_stop));
  j.integer("status_invalid_argument", static_cast<long long>(k.status_invalid_argument));
  j.integer("status_not_ready", static_cast<long long>(k.status_not_ready));
  j.integer("qp_solves", static_cast<long long>(k.qp_solves));
  j.integer("qp_fallbacks", static_cast<long long>(k.qp_fallbacks));
  j.integer("terrain_rejected", static_cast<long long>(k.terrain_rejected));
  j.begin_object("fault_ticks");
  for (int b = 0; b < SW_NUM_FAULT_BITS; ++b) j.integer(bit_name(b), static_cast<long long>(k.fault_ticks[b]));
  j.end_object();
  j.end_object();
}

void controller(Json& j, const RunResult& r) {
  j.begin_object("controller");
  j.string("config_yaml", r.controller_config);
  j.string("config_path", r.controller_config_path);
  j.string("error", r.controller_error);
  j.string("terrain_status", status_name(r.terrain_status));
  j.string("walk_status", status_name(r.walk_status));
  j.number("start_tilt_deg", r.start_tilt_rad * 180.0 / 3.14159265358979323846);
  j.begin_array("assumed_normals_W");
  for (int k = 0; k < kNumLegs; ++k) vec3(j, nullptr, r.assumed_normal_W[k]);
  j.end_array();
  j.end_object();
}

void options(Json& j, const RunOptions& o) {
  j.begin_object("options");
  j.string("terrain", terrain_name(o.terrain));
  if (o.terrain == TerrainKind::kBoxStep) {
    j.number("box_step_x_m", o.box_step.x_m);
    j.number("box_step_length_m", o.box_step.length_m);
    j.number("box_step_width_m", o.box_step.width_m);
    j.number("box_step_height_m", o.box_step.height_m);
  }
  j.number("angle_deg", o.angle_deg);
  j.number("mu_sim", o.mu_sim);
  j.number("mu_ctrl", o.mu_ctrl);
  j.string("torque_limits", torque_limit_name(o.torque_limits));
  j.string("preset", o.preset);
  j.string("torque_handling", !o.torque_rows ? "preset" : (*o.torque_rows ? "rows" : "cost"));
  j.boolean("sensor_noise", o.sensor_noise);
  j.integer("seed", static_cast<long long>(o.seed));
  j.number("distance_m", o.distance_m);
  j.number("max_time_s", effective_max_time_s(o));
  j.number("settle_s", o.settle_s);
  j.string("variant", o.variant);
  j.string("controller_yaml", o.controller_yaml);
  j.number("normal_error_deg", o.normal_error_deg);
  j.string("normal_error_mode", normal_error_mode_name(o.normal_error_mode));
  j.begin_object("truth");
  j.number("mass_scale", o.truth.mass_scale);
  vec3(j, "com_offset_B_m", o.truth.com_offset_B);
  j.number("torque_lag_s", o.truth.torque_lag_s);
  j.number("sensor_delay_s", o.truth.sensor_delay_s);
  j.end_object();
  j.integer("substeps", o.substeps);
  j.number("log_rate_hz", o.log_rate_hz);
  j.end_object();
}

void files_and_stances(Json& j, const RunResult& r) {
  j.begin_object("files");
  j.string("summary", r.summary_path);
  j.string("controller_log", r.controller_log_path);
  j.string("sim_log", r.sim_log_path);
  j.end_object();
  j.begin_array("stances");
  for (const StanceRecord& s : r.judge.stances) {
    j.begin_object();
    j.string("leg", kLegNames[s.leg]);
    j.number("t_touchdown_s", s.t_touchdown_s);
    j.number("t_liftoff_s", s.t_liftoff_s);
    j.number("slip_m", s.slip_m);
    j.boolean("open", s.open);
    j.boolean("controller_stance", s.controller_stance);
    j.end_object();
  }
  j.end_array();
}

}  // namespace

std::string summary_json(const RunResult& r) {
  Json j;
  j.begin_object();
  headline(j, r);
  criteria(j, r.judge);
  statuses(j, r.judge);
  qp(j, r);
  faults_and_counters(j, r);
  controller(j, r);
  options(j, r.options);
  files_and_stances(j, r);
  j.end_object();
  return j.text() + "\n";
}

void write_summary_json(const RunResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::invalid_argument("harness: cannot write '" + path + "'");
  f << summary_json(r);
  if (!f) throw std::invalid_argument("harness: error writing '" + path + "'");
}

// ---- controller log ----

std::string ControllerLog::header() {
  std::string h =
      "t_s,status,phase,swing_leg,faults,qp_status,qp_iterations,qp_kkt,wrench_residual,distance_est_m,"
      "com_des_x,com_des_y,com_des_z,com_est_x,com_est_y,com_est_z,com_true_x,com_true_y,com_true_z,"
      "base_est_x,base_est_y,base_est_z,base_true_x,base_true_y,base_true_z,"
      "rpy_est_r,rpy_est_p,rpy_est_y,rpy_true_r,rpy_true_p,rpy_true_y";
  // Appends piece by piece: g++ 12 reports a false -Wrestrict for chains of std::string operator+.
  const auto add = [&h](const char* a, const char* b, const char* c = "") {
    h.append(",").append(a).append(b).append(c);
  };
  for (const char* leg : kLegNames) {
    for (const char* what : {"grf_des_", "grf_est_", "f_sim_"})
      for (const char* ax : {"_x", "_y", "_z"}) add(what, leg, ax);
    for (const char* what :
         {"fn_sim_", "ft_sim_", "fn_des_", "ft_des_", "stance_", "contact_est_", "contact_sim_", "f_max_", "slip_"})
      add(what, leg);
  }
  for (int i = 0; i < kNumJoints; ++i) add("tau_pd_", std::to_string(i).c_str());
  for (int i = 0; i < kNumJoints; ++i) add("tau_", std::to_string(i).c_str());
  return h;
}

ControllerLog::ControllerLog(const std::string& path, double rate_hz, const std::array<Vec3, kNumLegs>& normal_W)
    : normal_W_(normal_W) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0.0 || rate_hz > 1000.0)
    throw std::invalid_argument("harness::ControllerLog: rate must be in (0, 1000] Hz, got " + std::to_string(rate_hz));
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw std::invalid_argument("harness::ControllerLog: cannot open '" + path + "'");
  every_ = std::max(1L, std::lround(1000.0 / rate_hz));
  std::fprintf(file_, "%s\n", header().c_str());
}

ControllerLog::~ControllerLog() {
  if (file_ != nullptr) std::fclose(file_);
}

namespace {

// A row is formatted with std::to_chars (several times faster than printf's %g, which dominated the logging cost).
class Row {
 public:
  void num(double v, int precision = 7) {
    if (n_ != 0) buf_[n_++] = ',';
    const auto r = std::to_chars(buf_ + n_, buf_ + kSize - 1, v, std::chars_format::general, precision);
    n_ = r.ec == std::errc{} ? static_cast<std::size_t>(r.ptr - buf_) : n_;
  }
  void integer(long long v) {
    if (n_ != 0) buf_[n_++] = ',';
    const auto r = std::to_chars(buf_ + n_, buf_ + kSize - 1, v);
    n_ = r.ec == std::errc{} ? static_cast<std::size_t>(r.ptr - buf_) : n_;
  }
  void v3(const double* v) {
    for (int i = 0; i < 3; ++i) num(v[i]);
  }
  void write(std::FILE* f) {
    buf_[n_++] = '\n';
    std::fwrite(buf_, 1, n_, f);
  }

 private:
  static constexpr std::size_t kSize = 8192;  // 259 numbers of at most 15 characters
  char buf_[kSize];
  std::size_t n_ = 0;
};

}  // namespace

void ControllerLog::maybe_write(long tick, const TruthSample& t, const ControllerSample& c) noexcept {
  if (file_ == nullptr || tick % every_ != 0) return;
  const sw_telemetry& tel = c.telemetry;
  const sw_telemetry_ext& ext = c.telemetry_ext;
  Row row;
  row.num(t.time_s, 9);
  row.integer(c.step_status);
  row.integer(c.command.phase);
  row.integer(c.command.swing_leg);
  row.integer(c.command.faults);
  row.integer(tel.qp_status);
  row.integer(tel.qp_iterations);
  row.num(tel.qp_kkt_residual, 6);
  row.num(ext.wrench_residual, 6);
  row.num(tel.distance_walked_m, 6);
  row.v3(tel.com_des_W);
  row.v3(ext.com_est_W);
  row.v3(t.com_W.data());
  row.v3(tel.base_pos_W);
  row.v3(t.base_pos_W.data());
  row.v3(ext.base_rpy_rad);
  row.v3(t.base_rpy_rad.data());
  for (int k = 0; k < kNumLegs; ++k) {
    row.v3(tel.grf_des_W[k]);
    row.v3(tel.grf_est_W[k]);
    row.v3(t.foot_force_W[k].data());
    const Vec3& n = t.foot_normal_W[k];
    const Vec3& f_sim = t.foot_force_W[k];
    const double fn = f_sim.dot(n);
    const Vec3 fd(tel.grf_des_W[k][0], tel.grf_des_W[k][1], tel.grf_des_W[k][2]);
    const Vec3& na = normal_W_[static_cast<std::size_t>(k)];
    const double fnd = fd.dot(na);
    row.num(fn);
    row.num((f_sim - fn * n).norm());
    row.num(fnd);
    row.num((fd - fnd * na).norm());
    row.integer(ext.stance[k]);
    row.integer(ext.contact_est[k]);
    row.integer(t.foot_contact[k] ? 1 : 0);
    row.num(ext.f_max_N[k], 6);
    row.num(t.foot_slip_m[k], 6);
  }
  for (int i = 0; i < kNumJoints; ++i) row.num(ext.tau_pd_Nm[i], 6);
  for (int i = 0; i < kNumJoints; ++i) row.num(c.command.tau_Nm[i], 6);
  row.write(file_);
}

}  // namespace steepwalk::harness
