#include "steepwalk/sim/contact.hpp"

#include "steepwalk/sim/integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace steepwalk::sim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("steepwalk::sim::ContactModel: " + what); }

}  // namespace

std::vector<ContactSphere> hyq_contact_spheres(const model::HyqModel& m) {
  std::vector<ContactSphere> s;
  for (model::Leg leg : model::kAllLegs) s.push_back({model::body_index(leg, 2), m.foot_offset(leg), m.foot_radius()});
  const auto bodies = m.bodies();
  for (model::Leg leg : model::kAllLegs) {
    const int upper = model::body_index(leg, 1);
    const int lower = model::body_index(leg, 2);
    // Thigh: from the upper-leg frame origin (HFE) to the knee joint origin, expressed in the upper-leg frame.
    s.push_back({upper, Vec3::Zero(), 0.04});
    s.push_back({upper, bodies[lower].p_parent_joint, 0.04});
    // Shin: from the knee (lower-leg origin) towards the foot, stopping 0.06 m short of the foot centre.
    const Vec3 foot = m.foot_offset(leg);
    s.push_back({lower, Vec3::Zero(), 0.02});
    s.push_back({lower, foot * std::max(0.0, 1.0 - 0.06 / foot.norm()), 0.02});
  }
  const Vec3 hip = m.hip_position(model::Leg::kLF).cwiseAbs();
  const double hx = hip.x() + 0.10;
  const double hy = hip.y() - 0.02;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double z : {-0.10, 0.08}) s.push_back({0, Vec3(sx * hx, sy * hy, z), 0.0});
  return s;
}

ContactModel::ContactModel(std::span<const ContactSphere> spheres, const Terrain& terrain,
                           const ContactParameters& p, int max_body)
    : terrain_(terrain), params_(p) {
  if (spheres.size() > static_cast<std::size_t>(kMaxContactSpheres))
    fail("at most " + std::to_string(kMaxContactSpheres) + " contact spheres, got " + std::to_string(spheres.size()));
  const auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0) fail(std::string(name) + " must be > 0, got " + std::to_string(v));
  };
  const auto non_negative = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0) fail(std::string(name) + " must be >= 0, got " + std::to_string(v));
  };
  positive(p.stiffness_normal, "stiffness_normal");
  positive(p.stiffness_tangential, "stiffness_tangential");
  non_negative(p.damping_normal, "damping_normal");
  non_negative(p.damping_tangential, "damping_tangential");
  non_negative(p.mu_static, "mu_static");
  non_negative(p.mu_kinetic, "mu_kinetic");
  if (p.mu_kinetic > p.mu_static)
    fail("mu_kinetic must be <= mu_static, got " + std::to_string(p.mu_kinetic) + " > " + std::to_string(p.mu_static));
  num_spheres_ = static_cast<int>(spheres.size());
  for (int k = 0; k < num_spheres_; ++k) {
    const ContactSphere& c = spheres[k];
    if (c.body < 0 || c.body >= max_body)
      fail("sphere " + std::to_string(k) + ": body must be in [0, " + std::to_string(max_body - 1) + "], got " +
           std::to_string(c.body));
    if (!c.center_B.allFinite() || !std::isfinite(c.radius) || c.radius < 0.0)
      fail("sphere " + std::to_string(k) + ": radius must be >= 0 and finite, got " + std::to_string(c.radius));
    spheres_[k] = c;
  }
  reset();
}

void ContactModel::reset() noexcept {
  for (int k = 0; k < kMaxContactSlots; ++k) {
    slots_[k] = ContactState{};
    slots_[k].sphere = k / kMaxTerrainFeatures;
    slots_[k].feature = k % kMaxTerrainFeatures;
  }
}

std::span<const ExternalForce> ContactModel::compute(const Dynamics& dyn, double h) noexcept {
  int count = 0;
  std::array<bool, kMaxContactSlots> touched{};
  std::array<TerrainFeature, kMaxTerrainFeatures> features;
  const ContactParameters& p = params_;
  for (int k = 0; k < num_spheres_; ++k) {
    const ContactSphere& sp = spheres_[k];
    const Vec3 c_W = dyn.body_position_W(sp.body) + dyn.body_rotation_W(sp.body) * sp.center_B;
    const int nf = terrain_.query(c_W, sp.radius, features);
    for (int f = 0; f < nf; ++f) {
      const TerrainFeature& tf = features[f];
      const double delta = sp.radius - tf.distance;
      if (delta <= 0.0) continue;
      const int slot_index = k * kMaxTerrainFeatures + tf.feature;
      ContactState& st = slots_[slot_index];
      touched[slot_index] = true;
      const Vec3& n = tf.normal_W;
      const Vec3 point = c_W - tf.distance * n;
      const Vec3 v = dyn.point_velocity_W(sp.body, point);
      const double v_n = v.dot(n);
      const Vec3 v_t = v - v_n * n;
      const double f_n = std::max(0.0, p.stiffness_normal * delta - p.damping_normal * v_n);
      if (!st.active) st.tangential_displacement_W.setZero();
      // Advance the anchor spring with the material slip velocity, kept in the current tangent plane.
      Vec3 s = st.tangential_displacement_W + h * v_t;
      s -= s.dot(n) * n;
      Vec3 f_t = -p.stiffness_tangential * s - p.damping_tangential * v_t;
      const double f_t_norm = f_t.norm();
      bool sliding = false;
      if (f_t_norm > p.mu_static * f_n) {
        sliding = true;
        f_t = f_t_norm > 0.0 ? Vec3(f_t * (p.mu_kinetic * f_n / f_t_norm)) : Vec3::Zero();
        s = -f_t / p.stiffness_tangential;
      }
      st.active = true;
      st.sliding = sliding;
      st.penetration = delta;
      st.point_W = point;
      st.normal_W = n;
      st.force_W = f_n * n + f_t;
      st.tangential_displacement_W = s;
      forces_[count++] = ExternalForce{sp.body, st.force_W, point};
    }
  }
  for (int k = 0; k < num_spheres_ * kMaxTerrainFeatures; ++k) {
    if (!touched[k] && slots_[k].active) {
      slots_[k].active = false;
      slots_[k].sliding = false;
      slots_[k].force_W.setZero();
      slots_[k].penetration = 0.0;
      slots_[k].tangential_displacement_W.setZero();
    }
  }
  return std::span<const ExternalForce>(forces_.data(), static_cast<std::size_t>(count));
}

Vec3 ContactModel::sphere_force_W(int k) const noexcept {
  Vec3 f = Vec3::Zero();
  for (int j = 0; j < kMaxTerrainFeatures; ++j) {
    const ContactState& st = slots_[k * kMaxTerrainFeatures + j];
    if (st.active) f += st.force_W;
  }
  return f;
}

void contact_euler_step(Dynamics& dyn, ContactModel& contacts, State& s, const JointVec& tau,
                        std::span<const ExternalForce> extra, double h, bool kinematics_current) noexcept {
  if (!kinematics_current) dyn.kinematics(s);
  const std::span<const ExternalForce> fc = contacts.compute(dyn, h);
  std::array<ExternalForce, kMaxContactSlots + kMaxExtraForces> all;
  std::size_t n = 0;
  for (const ExternalForce& f : fc) all[n++] = f;
  for (std::size_t k = 0; k < extra.size() && k < static_cast<std::size_t>(kMaxExtraForces); ++k) all[n++] = extra[k];
  // Semi-implicit Euler (integrator.hpp) on the kinematic pass already made for the contacts.
  GenVector udot;
  dyn.accelerations_after_kinematics(s, tau, std::span<const ExternalForce>(all.data(), n), udot);
  s.u += h * udot;
  const GenVector u = s.u;
  integrate_configuration(s, u, h);
}

}  // namespace steepwalk::sim
