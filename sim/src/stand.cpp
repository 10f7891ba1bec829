#include "steepwalk/sim/stand.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace steepwalk::sim {

StandResult run_pd_stand(const model::HyqModel& m, const StandConfig& c) {
  if (!std::isfinite(c.duration_s) || c.duration_s <= 0.0)
    throw std::invalid_argument("run_pd_stand: duration_s must be > 0, got " + std::to_string(c.duration_s));
  const double th = c.angle_deg * std::numbers::pi / 180.0;
  const Terrain terrain = c.terrain == StandConfig::TerrainKind::kGroove ? Terrain::groove(th)
                          : c.terrain == StandConfig::TerrainKind::kSlope ? Terrain::inclined(th)
                                                                          : Terrain::flat();
  SimulatorOptions o;
  o.seed = c.seed;
  o.substeps = c.substeps;
  o.contact.mu_static = c.mu;
  o.contact.mu_kinetic = c.mu;
  Simulator sim(m, terrain, o);
  const model::JointVector q_ref = sim.state().q;
  const Mat3 R_WB = sim.state().quat_WB.toRotationMatrix();
  const Vec3 g_B = R_WB.transpose() * o.dynamics.gravity_W;
  const double weight = m.total_mass() * 9.81;
  model::JointVector tau_ff;
  for (model::Leg leg : model::kAllLegs) {
    const Vec3 q_leg = model::leg_joints(q_ref, leg);
    Vec3 f_W(0.0, 0.0, 0.25 * weight);
    if (c.terrain == StandConfig::TerrainKind::kGroove) {
      const double side = m.foot_position(leg, q_leg).y() >= 0.0 ? 1.0 : -1.0;
      f_W = 0.25 * weight / std::cos(th) * Vec3(0.0, -side * std::sin(th), std::cos(th));
    }
    const Vec3 tau = m.leg_gravity_torques(leg, q_leg, g_B) - m.foot_jacobian(leg, q_leg).transpose() * (R_WB.transpose() * f_W);
    model::set_leg_joints(tau_ff, leg, tau);
  }
  // The robot starts already standing: the actuators deliver the holding torques from the first tick (otherwise
  // the 5 ms torque lag would drop the robot onto its feet first).
  sim.set_applied_torques(tau_ff);
  if (!c.log_path.empty()) sim.open_log(c.log_path);
  const double z0 = sim.state().p_WB.z();
  StandResult r;
  const long periods = std::lround(c.duration_s / o.control_period_s);
  sw_sensors s{};
  for (int j = 0; j < 12; ++j) {
    s.q_rad[j] = q_ref[j];
    s.qd_rad_s[j] = 0.0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  int last_percent = -1;
  for (long k = 0; k < periods; ++k) {
    model::JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = tau_ff[j] + c.kp_Nm_rad * (q_ref[j] - s.q_rad[j]) - c.kd_Nm_s_rad * s.qd_rad_s[j];
    s = sim.step(tau);
    for (model::Leg leg : model::kAllLegs) r.max_foot_slip_m = std::max(r.max_foot_slip_m, sim.foot_slip_m(leg));
    if (c.progress && (k & 1023) == 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const int percent = static_cast<int>(100 * k / periods);
      if (wall > 2.0 && percent != last_percent) {
        std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(static_cast<std::size_t>(percent / 2), '#').c_str(), percent);
        last_percent = percent;
      }
    }
  }
  if (c.progress && last_percent >= 0) std::fprintf(stderr, "\r[%s] 100%%\n", std::string(50, '#').c_str());
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_time_s = sim.time_s();
  r.steps_per_s = r.wall_s > 0.0 ? static_cast<double>(periods) / r.wall_s : 0.0;
  r.base_drop_m = z0 - sim.state().p_WB.z();
  for (model::Leg leg : model::kAllLegs) r.all_feet_in_contact = r.all_feet_in_contact && sim.foot_in_contact(leg);
  return r;
}

std::string to_json(const StandResult& r) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "{\"max_foot_slip_m\": %.9g, \"base_drop_m\": %.9g, \"sim_time_s\": %.6f, \"wall_s\": %.6f, "
                "\"steps_per_s\": %.1f, \"all_feet_in_contact\": %s}",
                r.max_foot_slip_m, r.base_drop_m, r.sim_time_s, r.wall_s, r.steps_per_s,
                r.all_feet_in_contact ? "true" : "false");
  return buf;
}

}  // namespace steepwalk::sim
