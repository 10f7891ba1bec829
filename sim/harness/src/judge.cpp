#include "steepwalk/harness/judge.hpp"

#include <steepwalk/sim/contact.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace steepwalk::harness {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kTickHistogramUs = 20000;  // sw_step wall times beyond 20 ms land in the overflow bin

const char* relation_text(bool at_least) { return at_least ? ">=" : "<="; }

Criterion criterion(std::string name, double value, double threshold, bool at_least, std::string detail = {}) {
  Criterion c;
  c.name = std::move(name);
  c.value = value;
  c.threshold = threshold;
  c.relation = relation_text(at_least);
  c.pass = at_least ? value >= threshold : value <= threshold;
  c.detail = std::move(detail);
  return c;
}

double percentile_us(const std::vector<std::uint32_t>& histogram, long samples, double q) {
  if (samples <= 0) return 0.0;
  const double target = q * static_cast<double>(samples);
  double cumulative = 0.0;
  for (std::size_t k = 0; k < histogram.size(); ++k) {
    cumulative += histogram[k];
    if (cumulative >= target) return static_cast<double>(k) + 0.5;  // bin centre, 1 µs bins
  }
  return static_cast<double>(histogram.size());
}

}  // namespace

Vec3 rpy_from_quaternion(const Eigen::Quaterniond& q_in) noexcept {
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return {roll, pitch, yaw};
}

double cone_margin(const Vec3& f, const Vec3& n, double mu) noexcept {
  const double fn = f.dot(n);
  const double ft = (f - fn * n).norm();
  return mu * fn - ft;
}

std::vector<std::string> hyq_sphere_names(const model::HyqModel& m) {
  const std::vector<sim::ContactSphere> spheres = sim::hyq_contact_spheres(m);
  std::vector<std::string> names;
  names.reserve(spheres.size());
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const int body = spheres[k].body;
    std::string name;
    if (k < static_cast<std::size_t>(kNumLegs)) {
      name = std::string(model::leg_name(model::kAllLegs[k])) + "_foot";
    } else if (body == 0) {
      name = "trunk#" + std::to_string(k);
    } else {
      const int leg = (body - 1) / 3;
      const int link = (body - 1) % 3;
      static constexpr const char* kLink[] = {"hip", "thigh", "shin"};
      name = std::string(model::leg_name(model::kAllLegs[static_cast<std::size_t>(leg)])) + "_" + kLink[link] + "#" +
             std::to_string(k);
    }
    names.push_back(std::move(name));
  }
  return names;
}

TruthSample truth_sample(const sim::Simulator& s) {
  TruthSample t;
  const sim::State& st = s.state();
  t.time_s = s.time_s();
  t.base_pos_W = st.p_WB;
  t.base_rpy_rad = rpy_from_quaternion(st.quat_WB);
  const model::JointVector q = st.q;
  // True CoM from the simulator's body poses of this state (Simulator::step ends with a kinematic pass).
  const sim::Dynamics& dyn = s.dynamics();
  const auto bodies = s.model().bodies();
  Vec3 weighted = Vec3::Zero();
  double mass = 0.0;
  for (int b = 0; b < model::kNumBodies; ++b) {
    const model::RigidBodyInertia& in = bodies[static_cast<std::size_t>(b)].inertia;
    weighted += in.mass * (dyn.body_position_W(b) + dyn.body_rotation_W(b) * in.com);
    mass += in.mass;
  }
  t.com_W = weighted / mass;
  const sim::ContactModel& c = s.contacts();
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    t.foot_contact[k] = s.foot_in_contact(leg);
    t.foot_slip_m[k] = t.foot_contact[k] ? s.foot_slip_m(leg) : 0.0;
    t.foot_force_W[k] = s.foot_force_W(leg);
    // The normal of the deepest active slot of the foot (a foot near the groove's apex may touch both walls).
    const sim::ContactState* deepest = nullptr;
    for (int f = 0; f < sim::kMaxTerrainFeatures; ++f) {
      const sim::ContactState& cs = c.slot(k * sim::kMaxTerrainFeatures + f);
      if (cs.active && (deepest == nullptr || cs.penetration > deepest->penetration)) deepest = &cs;
    }
    if (deepest != nullptr) {
      t.foot_normal_W[k] = deepest->normal_W;
    } else {
      std::array<sim::TerrainFeature, sim::kMaxTerrainFeatures> feats;
      const int nf = c.terrain().query(s.foot_position_W(leg), 1.0, feats);
      t.foot_normal_W[k] = Vec3::UnitZ();
      double best = kInf;
      for (int f = 0; f < nf; ++f)
        if (feats[f].distance < best) {
          best = feats[f].distance;
          t.foot_normal_W[k] = feats[f].normal_W;
        }
    }
    const Vec3 lim =
        s.model().torque_limits(leg, model::leg_joints(q, leg), s.options().torque_limit_model);
    for (int j = 0; j < 3; ++j) t.tau_limit_Nm[model::joint_index(leg, j)] = lim[j];
  }
  for (int j = 0; j < kNumJoints; ++j) t.tau_cmd_Nm[j] = s.tau_commanded()[j];
  for (int k = kNumLegs; k < c.num_spheres() && k < 64; ++k)
    for (int f = 0; f < sim::kMaxTerrainFeatures; ++f)
      if (c.slot(k * sim::kMaxTerrainFeatures + f).active) t.link_contact_mask |= std::uint64_t{1} << k;
  return t;
}

Judge::Judge(JudgeCriteria criteria) : criteria_(std::move(criteria)), tick_us_histogram_(kTickHistogramUs + 1, 0) {
  const auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("harness::Judge: ") + name + " must be > 0, got " + std::to_string(v));
  };
  if (!std::isfinite(criteria_.distance_m) || criteria_.distance_m < 0.0)
    throw std::invalid_argument("harness::Judge: distance_m must be >= 0, got " + std::to_string(criteria_.distance_m));
  positive(criteria_.max_tilt_deg, "max_tilt_deg");
  positive(criteria_.max_drop_m, "max_drop_m");
  positive(criteria_.max_stance_slip_m, "max_stance_slip_m");
  positive(criteria_.mu_sim, "mu_sim");
  positive(criteria_.mu_ctrl, "mu_ctrl");
  positive(criteria_.control_period_s, "control_period_s");
  if (!(criteria_.min_ok_fraction >= 0.0 && criteria_.min_ok_fraction <= 1.0))
    throw std::invalid_argument("harness::Judge: min_ok_fraction must be in [0, 1], got " +
                                std::to_string(criteria_.min_ok_fraction));
}

void Judge::start(const TruthSample& first) {
  started_ = true;
  start_base_W_ = first.base_pos_W;
  start_com_W_ = first.com_W;
  last_ = first;
  for (int k = 0; k < kNumLegs; ++k) {
    in_contact_[k] = first.foot_contact[k];
    touchdown_s_[k] = first.time_s;
    stance_slip_m_[k] = first.foot_contact[k] ? first.foot_slip_m[k] : 0.0;
    stance_ctrl_[k] = false;
  }
}

void Judge::close_stance(int leg, double t_s, bool open) {
  StanceRecord r;
  r.leg = leg;
  r.t_touchdown_s = touchdown_s_[leg];
  r.t_liftoff_s = t_s;
  r.slip_m = stance_slip_m_[leg];
  r.open = open;
  r.controller_stance = stance_ctrl_[leg];
  report_.stances.push_back(r);
  ++report_.stances_per_foot[leg];
  report_.max_slip_per_foot_m[leg] = std::max(report_.max_slip_per_foot_m[leg], r.slip_m);
  report_.max_stance_slip_m = std::max(report_.max_stance_slip_m, r.slip_m);
}

void Judge::observe(const TruthSample& t, const ControllerSample* ctrl) {
  if (!started_) start(t);
  const double dt = criteria_.control_period_s;
  JudgeReport& r = report_;
  r.sim_time_s = t.time_s;

  // ---- fall: from the true base pose ----
  const double drop = start_base_W_.z() - t.base_pos_W.z();
  r.max_base_drop_m = std::max(r.max_base_drop_m, drop);
  const double roll_deg = std::abs(t.base_rpy_rad.x()) * kRadToDeg;
  const double pitch_deg = std::abs(t.base_rpy_rad.y()) * kRadToDeg;
  r.max_abs_roll_deg = std::max(r.max_abs_roll_deg, roll_deg);
  r.max_abs_pitch_deg = std::max(r.max_abs_pitch_deg, pitch_deg);
  if (!r.fell) {
    std::string why;
    if (roll_deg >= criteria_.max_tilt_deg) why = "roll " + std::to_string(roll_deg) + " deg";
    else if (pitch_deg >= criteria_.max_tilt_deg) why = "pitch " + std::to_string(pitch_deg) + " deg";
    else if (drop > criteria_.max_drop_m) why = "base " + std::to_string(drop) + " m below its start height";
    if (!why.empty()) {
      r.fell = true;
      r.fall_time_s = t.time_s;
      r.fall_reason = why;
    }
  }
  r.distance_m = t.base_pos_W.x() - start_base_W_.x();
  r.com_distance_m = t.com_W.x() - start_com_W_.x();

  // ---- slip per stance: the simulator's slip is the largest since touchdown, so its last in-contact value is
  // the stance's slip; a stance closes at the first tick without contact ----
  for (int k = 0; k < kNumLegs; ++k) {
    if (t.foot_contact[k]) {
      if (!in_contact_[k]) {
        in_contact_[k] = true;
        touchdown_s_[k] = t.time_s;
        stance_slip_m_[k] = 0.0;
        stance_ctrl_[k] = false;
      }
      if (ctrl != nullptr && ctrl->have_telemetry && ctrl->telemetry_ext.stance[k] != 0) stance_ctrl_[k] = true;
      stance_slip_m_[k] = std::max(stance_slip_m_[k], t.foot_slip_m[k]);
      if (stance_slip_m_[k] > criteria_.max_stance_slip_m && r.first_slip_violation_s < 0.0)
        r.first_slip_violation_s = t.time_s;
    } else if (in_contact_[k]) {
      in_contact_[k] = false;
      close_stance(k, t.time_s, false);
    }
  }

  // ---- link contact ----
  if (t.link_contact_mask != 0) {
    if (!r.link_contact) r.first_link_contact_s = t.time_s;
    r.link_contact = true;
    ++r.link_contact_ticks;
    r.link_contact_mask |= t.link_contact_mask;
  }

  // ---- torque saturation (ground truth: what the simulator was commanded against the model's limit) ----
  for (int j = 0; j < kNumJoints; ++j)
    if (std::abs(t.tau_cmd_Nm[j]) >= t.tau_limit_Nm[j] * (1.0 - 1e-9)) r.saturation_s[j] += dt;

  // ---- simulated forces on the true circular cone ----
  const auto stance_leg = [&](int k) {
    return ctrl == nullptr || !ctrl->have_telemetry || ctrl->telemetry_ext.stance[k] != 0;
  };
  for (int k = 0; k < kNumLegs; ++k) {
    if (!t.foot_contact[k] || !stance_leg(k)) continue;
    const Vec3& f = t.foot_force_W[k];
    if (f.dot(t.foot_normal_W[k]) < criteria_.cone_min_normal_N) continue;
    const double m = cone_margin(f, t.foot_normal_W[k], criteria_.mu_sim);
    if (m < r.min_cone_margin_N) {
      r.min_cone_margin_N = m;
      r.min_cone_margin_time_s = t.time_s;
      r.min_cone_margin_leg = k;
    }
  }

  last_ = t;
  if (ctrl == nullptr) return;

  // ---- controller statuses and faults ----
  ++r.ticks;
  switch (ctrl->step_status) {
    case SW_OK: ++r.status_ok; break;
    case SW_DEGRADED: ++r.status_degraded; break;
    case SW_SAFE_STOP:
      ++r.status_safe_stop;
      if (!r.safe_stop) r.first_safe_stop_s = t.time_s;
      r.safe_stop = true;
      break;
    case SW_ERR_NOT_READY: ++r.status_not_ready; break;
    default: ++r.status_invalid; break;
  }
  for (int b = 0; b < SW_NUM_FAULT_BITS; ++b)
    if ((ctrl->command.faults >> b) & 1u) ++r.fault_ticks[static_cast<std::size_t>(b)];
  ++r.phase_ticks[ctrl->command.phase];
  if (ctrl->tick_wall_s >= 0.0) {
    const double us = ctrl->tick_wall_s * 1e6;
    const std::size_t bin = std::min(kTickHistogramUs, static_cast<std::size_t>(std::max(0.0, us)));
    ++tick_us_histogram_[bin];
    tick_us_sum_ += us;
    if (us > r.tick_time.max_us || r.tick_time.max_tick < 0) {
      r.tick_time.max_us = us;
      r.tick_time.max_tick = r.tick_time.samples;
      r.tick_time.max_time_s = t.time_s;
    }
    ++r.tick_time.samples;
  }
  if (!ctrl->have_telemetry) return;

  // ---- QP statistics ----
  const sw_telemetry& tel = ctrl->telemetry;
  const sw_telemetry_ext& ext = ctrl->telemetry_ext;
  ++r.qp_samples;
  ++r.qp_status_counts[tel.qp_status];
  if (tel.qp_status != 0) ++r.qp_uncertified;
  qp_iterations_sum_ += tel.qp_iterations;
  r.qp_iterations_max = std::max(r.qp_iterations_max, static_cast<int>(tel.qp_iterations));
  if (std::isfinite(tel.qp_kkt_residual)) r.qp_kkt_max = std::max(r.qp_kkt_max, tel.qp_kkt_residual);
  if (std::isfinite(ext.wrench_residual)) {
    wrench_residual_sum_ += ext.wrench_residual;
    r.wrench_residual_max = std::max(r.wrench_residual_max, ext.wrench_residual);
  }

  // ---- desired forces on the controller's cone (its μ, the normals it was given) ----
  for (int k = 0; k < kNumLegs; ++k) {
    if (ext.stance[k] == 0) continue;
    const Vec3 f(tel.grf_des_W[k][0], tel.grf_des_W[k][1], tel.grf_des_W[k][2]);
    const Vec3& n = criteria_.assumed_normal_W[static_cast<std::size_t>(k)];
    if (f.dot(n) < criteria_.cone_min_normal_N) continue;
    const double m = cone_margin(f, n, criteria_.mu_ctrl);
    if (m < r.min_cone_margin_des_N) {
      r.min_cone_margin_des_N = m;
      r.min_cone_margin_des_time_s = t.time_s;
      r.min_cone_margin_des_leg = k;
    }
  }

  // ---- feedback ratio over the stance legs' joints (paper Sec. 4.2.2) ----
  for (int k = 0; k < kNumLegs; ++k) {
    if (ext.stance[k] == 0) continue;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * k + j;
      pd_integral_ += std::abs(ext.tau_pd_Nm[i]) * dt;
      tau_integral_ += std::abs(ctrl->command.tau_Nm[i]) * dt;
    }
  }
}

void Judge::finish(const TruthSample& last) {
  if (!started_) start(last);
  for (int k = 0; k < kNumLegs; ++k)
    if (in_contact_[k]) {
      stance_slip_m_[k] = std::max(stance_slip_m_[k], last.foot_contact[k] ? last.foot_slip_m[k] : 0.0);
      close_stance(k, last.time_s, true);
      in_contact_[k] = false;
    }
}

JudgeReport Judge::report() const {
  JudgeReport r = report_;
  // Stances still open are scored with what they have so far.
  for (int k = 0; k < kNumLegs; ++k)
    if (in_contact_[k]) {
      r.max_slip_per_foot_m[k] = std::max(r.max_slip_per_foot_m[k], stance_slip_m_[k]);
      r.max_stance_slip_m = std::max(r.max_stance_slip_m, stance_slip_m_[k]);
    }
  r.ok_fraction = r.ticks > 0 ? static_cast<double>(r.status_ok) / static_cast<double>(r.ticks) : 0.0;
  r.qp_iterations_mean = r.qp_samples > 0 ? qp_iterations_sum_ / static_cast<double>(r.qp_samples) : 0.0;
  r.wrench_residual_mean = r.qp_samples > 0 ? wrench_residual_sum_ / static_cast<double>(r.qp_samples) : 0.0;
  r.feedback_ratio = tau_integral_ > 0.0 ? pd_integral_ / tau_integral_ : std::numeric_limits<double>::quiet_NaN();
  if (r.tick_time.samples > 0) {
    r.tick_time.mean_us = tick_us_sum_ / static_cast<double>(r.tick_time.samples);
    r.tick_time.p50_us = percentile_us(tick_us_histogram_, r.tick_time.samples, 0.50);
    r.tick_time.p99_us = percentile_us(tick_us_histogram_, r.tick_time.samples, 0.99);
  }
  for (int k = criteria_.num_foot_spheres; k < 64; ++k)
    if ((r.link_contact_mask >> k) & 1u)
      r.link_contact_names.push_back(static_cast<std::size_t>(k) < criteria_.sphere_names.size()
                                         ? criteria_.sphere_names[static_cast<std::size_t>(k)]
                                         : "sphere#" + std::to_string(k));

  const JudgeCriteria& c = criteria_;
  r.criteria.clear();
  r.criteria.push_back(criterion("distance", r.distance_m, c.distance_m - c.distance_tolerance_m, true,
                                 "true forward travel of the base (m)"));
  Criterion fall = criterion("no_fall", r.fell ? 1.0 : 0.0, 0.0, false,
                             r.fell ? "fell at t = " + std::to_string(r.fall_time_s) + " s: " + r.fall_reason
                                    : "max |roll| " + std::to_string(r.max_abs_roll_deg) + " deg, max |pitch| " +
                                          std::to_string(r.max_abs_pitch_deg) + " deg, max drop " +
                                          std::to_string(r.max_base_drop_m) + " m");
  fall.relation = "==";
  r.criteria.push_back(fall);
  r.criteria.push_back(criterion("stance_slip", r.max_stance_slip_m, c.max_stance_slip_m, false,
                                 "largest slip of a foot during one stance (m)"));
  Criterion link = criterion("no_link_contact", static_cast<double>(r.link_contact_ticks), 0.0, false,
                             "ticks with a shin, thigh or trunk sphere touching the terrain");
  link.relation = "==";
  r.criteria.push_back(link);
  Criterion safe = criterion("no_safe_stop", static_cast<double>(r.status_safe_stop), 0.0, false,
                             "ticks returning SW_SAFE_STOP");
  safe.relation = "==";
  r.criteria.push_back(safe);
  r.criteria.push_back(criterion("ok_fraction", r.ok_fraction, c.min_ok_fraction, true, "fraction of ticks SW_OK"));
  Criterion qp = criterion("qp_certified", static_cast<double>(r.qp_uncertified), 0.0, false,
                           "ticks whose QP answer was not certified (qp_status != solved)");
  qp.relation = "==";
  if (r.qp_samples == 0) {
    qp.pass = false;
    qp.detail = "no QP telemetry";
  }
  r.criteria.push_back(qp);
  r.pass = std::all_of(r.criteria.begin(), r.criteria.end(), [](const Criterion& x) { return x.pass; });
  return r;
}

}  // namespace steepwalk::harness
