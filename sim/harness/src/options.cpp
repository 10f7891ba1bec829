// The parts of the harness that need no controller: option names, the truth model, the operator's terrain and the
// start pose. (run.cpp is the only file that calls the C ABI.)
#include "steepwalk/harness/run.hpp"
#include "steepwalk/harness/start.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace steepwalk::harness {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Paper Table 1 (SW-GAIT-001): one gait cycle is 4 legs × (t_mcom 4 + unload 2.5 + swing 2 + load 2.5) s = 44 s, in
// which the body advances about 2·stepLoff = 0.22 m.
constexpr double kCycleTime_s = 44.0;
constexpr double kCycleAdvance_m = 0.22;

}  // namespace

const char* terrain_name(TerrainKind k) noexcept {
  switch (k) {
    case TerrainKind::kFlat: return "flat";
    case TerrainKind::kSlope: return "slope";
    case TerrainKind::kSlopeUp: return "slope-up";
    case TerrainKind::kGroove: return "groove";
    case TerrainKind::kBoxStep: return "box-step";
  }
  return "unknown";
}

const char* torque_limit_name(TorqueLimitMode m) noexcept {
  switch (m) {
    case TorqueLimitMode::kOn: return "on";
    case TorqueLimitMode::kOff: return "off";
    case TorqueLimitMode::kLever: return "lever";
  }
  return "unknown";
}

const char* normal_error_mode_name(NormalErrorMode m) noexcept {
  switch (m) {
    case NormalErrorMode::kSteeper: return "steeper";
    case NormalErrorMode::kRoll: return "roll";
  }
  return "unknown";
}

std::string abi_variant_name(const std::string& v) {
  if (v == "wbc") return "wbc";
  if (v == "high-gain-pd" || v == "high_gain_pd") return "high_gain_pd";
  if (v == "flat-normals" || v == "flat_normals") return "flat_normals";
  if (v == "gravity-comp" || v == "gravity-compensation" || v == "gravity_compensation") return "gravity_compensation";
  throw std::invalid_argument("harness: unknown controller variant '" + v +
                              "'; known: wbc, high-gain-pd, flat-normals, gravity-comp");
}

double nominal_walk_time_s(double distance_m) noexcept { return distance_m / kCycleAdvance_m * kCycleTime_s; }

double effective_max_time_s(const RunOptions& o) noexcept {
  return o.max_time_s > 0.0 ? o.max_time_s : 60.0 + 1.5 * nominal_walk_time_s(o.distance_m);
}

model::HyqModel perturbed_model(const TruthPerturbation& p) {
  if (!std::isfinite(p.mass_scale) || p.mass_scale < 0.5 || p.mass_scale > 2.0)
    throw std::invalid_argument("harness: truth mass_scale must be in [0.5, 2], got " + std::to_string(p.mass_scale));
  if (!p.com_offset_B.allFinite() || p.com_offset_B.norm() > 0.1)
    throw std::invalid_argument("harness: truth com_offset_B must be finite and at most 0.1 m, got |offset| = " +
                                std::to_string(p.com_offset_B.norm()));
  model::ModelParameters mp = model::ModelParameters::hyq();
  const model::HyqModel nominal(mp);
  const auto scale = [&](model::RigidBodyInertia& b) {
    b.mass *= p.mass_scale;
    b.inertia_com *= p.mass_scale;
  };
  scale(mp.trunk);
  for (model::LegParameters& leg : mp.legs)
    for (model::RigidBodyInertia& b : leg.link_inertia) scale(b);
  // The trunk is fixed in B, so moving its CoM by Δ·M/m_trunk moves the whole robot's CoM by Δ at every pose.
  const double total = nominal.total_mass() * p.mass_scale;
  mp.trunk.com += p.com_offset_B * (total / mp.trunk.mass);
  return model::HyqModel(mp);
}

sim::Terrain make_terrain(const RunOptions& o) {
  const double th = o.angle_deg * kDegToRad;
  switch (o.terrain) {
    case TerrainKind::kFlat: return sim::Terrain::flat();
    case TerrainKind::kSlope: return sim::Terrain::inclined(th);
    case TerrainKind::kSlopeUp:
      return sim::Terrain::plane(Vec3(-std::sin(th), 0.0, std::cos(th)), Vec3::Zero());
    case TerrainKind::kGroove: return sim::Terrain::groove(th);
    case TerrainKind::kBoxStep:
      return sim::Terrain::box_step(o.box_step.x_m, o.box_step.length_m, o.box_step.width_m, o.box_step.height_m);
  }
  throw std::invalid_argument("harness: unknown terrain kind " + std::to_string(static_cast<int>(o.terrain)));
}

Vec3 surface_normal_below(const sim::Terrain& terrain, const Vec3& p_W) noexcept {
  std::array<sim::TerrainFeature, sim::kMaxTerrainFeatures> f;
  const int n = terrain.query(p_W, 10.0, f);
  Vec3 normal = Vec3::UnitZ();
  double best = kInf;
  for (int k = 0; k < n; ++k)
    if (std::abs(f[k].distance) < best) {
      best = std::abs(f[k].distance);
      normal = f[k].normal_W;
    }
  return normal;
}

sw_terrain assumed_terrain(const sim::Simulator& s, const RunOptions& o) {
  sw_terrain t{};
  t.mu = o.mu_ctrl;
  const double e = o.normal_error_deg * kDegToRad;
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    Vec3 n = surface_normal_below(s.contacts().terrain(), s.foot_position_W(leg));
    // Rotation about the groove axis (world x). "Steeper": each wall's normal turned away from vertical (left
    // wall, n_y < 0: +e about +x; right wall, n_y > 0: −e); "roll": every normal +e about +x.
    double angle = e;
    if (o.normal_error_mode == NormalErrorMode::kSteeper && n.y() > 1e-12) angle = -e;
    n = (Eigen::AngleAxisd(angle, Vec3::UnitX()) * n).normalized();
    for (int i = 0; i < 3; ++i) t.normal_W[k][i] = n[i];
  }
  return t;
}

namespace {

// The stand with base orientation R_WB: the default pose's feet (rotated with the base) moved onto the surface below
// them and pressed preload_m into it, the base height that puts them there on average, then IK per leg.
bool stand_with_orientation(sim::Simulator& s, const Mat3& R_WB, double preload_m) {
  const model::HyqModel& m = s.model();
  const sim::Terrain& terrain = s.contacts().terrain();
  const model::JointVector& q0 = m.parameters().default_pose;
  const double r = m.foot_radius();
  std::array<Vec3, kNumLegs> centre_W{};
  double base_z = 0.0;
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    const Vec3 f_W = R_WB * m.foot_position(leg, model::leg_joints(q0, leg));  // relative to the base origin
    const Vec3 surface(f_W.x(), f_W.y(), terrain.height(f_W.x(), f_W.y()));
    const Vec3 n = surface_normal_below(terrain, surface + Vec3(0.0, 0.0, 0.05));
    centre_W[k] = surface + (r - preload_m) * n;
    base_z += 0.25 * (centre_W[k].z() - f_W.z());
  }
  sim::State st = s.state();
  st.p_WB = Vec3(0.0, 0.0, base_z);
  st.quat_WB = Eigen::Quaterniond(R_WB);
  st.u.setZero();
  for (model::Leg leg : model::kAllLegs) {
    const int k = static_cast<int>(leg);
    Vec3 q_leg;
    if (m.inverse_kinematics(leg, R_WB.transpose() * (centre_W[k] - st.p_WB), q_leg) != model::HyqModel::IkStatus::kOk)
      return false;
    for (int j = 0; j < 3; ++j) st.q[model::joint_index(leg, j)] = q_leg[j];
  }
  // The closed-form IK can answer kOk with a non-finite angle right at the edge of the workspace (fine tilt steps
  // reach it on the 50° plane): that pose is no stand.
  if (!st.q.allFinite() || !st.p_WB.allFinite()) return false;
  s.reset(st);
  return true;
}

}  // namespace

double reset_stand_level(sim::Simulator& s, double preload_m) {
  // The plane's tilt: the rotation taking +z to its normal. The base is tilted by the smallest fraction of it (in
  // 1/100 steps) for which every foot reaches the plane: level whenever the legs allow (a 15° slope), part-way on
  // a steep one (a single 50° plane cannot be stood on with a level base: its feet would be 0.5 m apart in height).
  // Fine steps, because on the 50° plane the tilt the legs need (≈ 29°) is close to the controller's attitude bound
  // (30°): coarser steps would start the robot beyond it.
  const Vec3 n = surface_normal_below(s.contacts().terrain(), Vec3(0.0, 0.0, 10.0));
  const Eigen::AngleAxisd full(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), n));
  constexpr int kSteps = 100;
  for (int k = 0; k <= kSteps; ++k) {
    const double fraction = static_cast<double>(k) / kSteps;
    const Mat3 R = Eigen::AngleAxisd(fraction * full.angle(), full.axis()).toRotationMatrix();
    if (stand_with_orientation(s, R, preload_m)) return fraction * full.angle();
  }
  return -1.0;
}

model::JointVector holding_torques(const sim::Simulator& s) {
  const model::HyqModel& m = s.model();
  const sim::State& st = s.state();
  const model::JointVector q = st.q;
  const Mat3 R_WB = st.quat_WB.toRotationMatrix();
  const Vec3 g_B = R_WB.transpose() * s.options().dynamics.gravity_W;
  const double weight = m.total_mass() * s.options().dynamics.gravity_W.norm();
  const sim::Terrain& terrain = s.contacts().terrain();
  model::JointVector tau = model::JointVector::Zero();
  for (model::Leg leg : model::kAllLegs) {
    const Vec3 q_leg = model::leg_joints(q, leg);
    // Groove: each foot pushes along its wall normal, W / (4 cos θ), which needs no friction; elsewhere a quarter
    // of the weight, vertical.
    Vec3 f_W(0.0, 0.0, 0.25 * weight);
    if (terrain.kind() == sim::Terrain::Kind::kGroove) {
      const Vec3 n = surface_normal_below(terrain, s.foot_position_W(leg));
      f_W = 0.25 * weight / std::max(0.1, n.z()) * n;
    }
    const Vec3 t = m.leg_gravity_torques(leg, q_leg, g_B) - m.foot_jacobian(leg, q_leg).transpose() * (R_WB.transpose() * f_W);
    model::set_leg_joints(tau, leg, t);
  }
  return tau;
}

}  // namespace steepwalk::harness
