#include "steepwalk/sim/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace steepwalk::sim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("steepwalk::sim: " + what); }

template <class T>
std::string str(const T& v) {
  std::ostringstream os;
  os.precision(17);
  if constexpr (std::is_arithmetic_v<T>) {
    os << v;
  } else {
    os << v.transpose();
  }
  return os.str();
}

void validate_body(int i, const TreeBody& b) {
  const std::string name = "body " + std::to_string(i);
  if (i == 0 && b.parent != -1) fail(name + ": the base must have parent -1, got " + std::to_string(b.parent));
  if (i > 0 && (b.parent < 0 || b.parent >= i))
    fail(name + ": parent must be in [0, " + std::to_string(i - 1) + "], got " + std::to_string(b.parent));
  if (!b.R_parent_joint.allFinite() || !b.p_parent_joint.allFinite() || !b.axis.allFinite())
    fail(name + ": non-finite joint frame or axis");
  if ((b.R_parent_joint.transpose() * b.R_parent_joint - Mat3::Identity()).norm() > 1e-9 ||
      b.R_parent_joint.determinant() < 0.0)
    fail(name + ": R_parent_joint is not a rotation");
  if (i > 0 && std::abs(b.axis.norm() - 1.0) > 1e-9) fail(name + ": axis must be unit, got " + str(b.axis));
  const auto& in = b.inertia;
  if (!std::isfinite(in.mass) || in.mass <= 0.0) fail(name + ": mass must be > 0, got " + str(in.mass));
  if (!in.com.allFinite() || !in.inertia_com.allFinite()) fail(name + ": non-finite com or inertia");
  if ((in.inertia_com - in.inertia_com.transpose()).norm() > 1e-12 * (1.0 + in.inertia_com.norm()))
    fail(name + ": inertia_com is not symmetric");
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(in.inertia_com);
  if (eig.eigenvalues().minCoeff() <= 0.0)
    fail(name + ": inertia_com must be positive definite, eigenvalues " + str(eig.eigenvalues()));
}

// R_parent_joint · Rot(axis, q). For a joint about a coordinate axis e_k (all of HyQ's: z) only two columns of
// R_parent_joint mix; any other unit axis takes Rodrigues' formula R = 1 + s a× + (1 − c) a×².
Mat3 joint_rotation(const Mat3& R_pj, const Vec3& axis, int axis_k, double q) noexcept {
  const double c = std::cos(q);
  const double sn = std::sin(q);
  if (axis_k >= 0) {
    const int k1 = (axis_k + 1) % 3;
    const int k2 = (axis_k + 2) % 3;
    Mat3 R;
    R.col(axis_k) = R_pj.col(axis_k);
    R.col(k1) = c * R_pj.col(k1) + sn * R_pj.col(k2);
    R.col(k2) = c * R_pj.col(k2) - sn * R_pj.col(k1);
    return R;
  }
  const Mat3 ax = skew(axis);
  const Mat3 rot = Mat3::Identity() + sn * ax + (1.0 - c) * Mat3(ax.lazyProduct(ax));
  return R_pj.lazyProduct(rot);
}

}  // namespace

MultibodyTree::MultibodyTree(std::span<const TreeBody> bodies, std::span<const JointProperties> joints) {
  if (bodies.empty() || bodies.size() > static_cast<std::size_t>(kMaxBodies))
    fail("number of bodies must be in [1, " + std::to_string(kMaxBodies) + "], got " + std::to_string(bodies.size()));
  if (joints.size() + 1 != bodies.size())
    fail("need one JointProperties per non-base body: " + std::to_string(bodies.size() - 1) + " expected, got " +
         std::to_string(joints.size()));
  num_bodies_ = static_cast<int>(bodies.size());
  for (int i = 0; i < num_bodies_; ++i) {
    validate_body(i, bodies[i]);
    bodies_[i] = bodies[i];
    const auto& in = bodies_[i].inertia;
    inertia6_[i] = sim::spatial_inertia(in.mass, in.com, in.inertia_com);
    total_mass_ += in.mass;
  }
  for (int j = 0; j + 1 < num_bodies_; ++j) {
    const JointProperties& p = joints[j];
    const std::string name = "joint " + std::to_string(j);
    if (!std::isfinite(p.damping) || p.damping < 0.0) fail(name + ": damping must be >= 0, got " + str(p.damping));
    if (!std::isfinite(p.friction_Nm) || p.friction_Nm < 0.0)
      fail(name + ": friction_Nm must be >= 0, got " + str(p.friction_Nm));
    if (std::isnan(p.lower) || std::isnan(p.upper) || !(p.lower < p.upper))
      fail(name + ": need lower < upper, got " + str(p.lower) + " and " + str(p.upper));
    joints_[j] = p;
  }
}

MultibodyTree MultibodyTree::from_hyq(const model::HyqModel& m) {
  std::array<TreeBody, model::kNumBodies> bodies{};
  std::array<JointProperties, model::kNumJoints> joints{};
  const auto src = m.bodies();
  for (int i = 0; i < model::kNumBodies; ++i) {
    bodies[i].parent = src[i].parent;
    bodies[i].R_parent_joint = src[i].R_parent_joint;
    bodies[i].p_parent_joint = src[i].p_parent_joint;
    bodies[i].axis = i == 0 ? Vec3::UnitZ() : src[i].axis_joint;
    bodies[i].inertia = src[i].inertia;
  }
  for (model::Leg leg : model::kAllLegs) {
    const model::LegParameters& lp = m.parameters().legs[static_cast<int>(leg)];
    for (int j = 0; j < model::kJointsPerLeg; ++j) {
      JointProperties& jp = joints[model::joint_index(leg, j)];
      jp.damping = lp.damping[j];
      jp.friction_Nm = lp.friction_Nm[j];
      jp.lower = m.joint_lower(leg)[j];
      jp.upper = m.joint_upper(leg)[j];
    }
  }
  return MultibodyTree(bodies, joints);
}

MultibodyTree MultibodyTree::single_body(const model::RigidBodyInertia& inertia) {
  TreeBody b;
  b.inertia = inertia;
  return MultibodyTree(std::span<const TreeBody>(&b, 1), std::span<const JointProperties>());
}

State State::zero(const MultibodyTree& tree) {
  State s;
  s.q = JointVec::Zero(tree.num_joints());
  s.u = GenVector::Zero(tree.num_dofs());
  return s;
}

Dynamics::Dynamics(const MultibodyTree& tree, const DynamicsOptions& options) : tree_(tree) {
  set_options(options);
  S_[0].setZero();
  for (int i = 1; i < tree_.num_bodies(); ++i) {
    S_[i].head<3>() = tree_.body(i).axis;
    S_[i].tail<3>().setZero();
    axis_k_[i] = -1;
    for (int k = 0; k < 3; ++k)
      if (tree_.body(i).axis == Vec3::Unit(k)) axis_k_[i] = k;
  }
  axis_k_[0] = -1;
}

void Dynamics::set_options(const DynamicsOptions& o) {
  if (!o.gravity_W.allFinite()) fail("DynamicsOptions.gravity_W must be finite, got " + str(o.gravity_W));
  if (!std::isfinite(o.limit_stiffness) || o.limit_stiffness < 0.0)
    fail("DynamicsOptions.limit_stiffness must be >= 0, got " + str(o.limit_stiffness));
  if (!std::isfinite(o.limit_damping) || o.limit_damping < 0.0)
    fail("DynamicsOptions.limit_damping must be >= 0, got " + str(o.limit_damping));
  if (!std::isfinite(o.friction_velocity) || o.friction_velocity <= 0.0)
    fail("DynamicsOptions.friction_velocity must be > 0, got " + str(o.friction_velocity));
  options_ = o;
}

void Dynamics::forward_pass(const State& s) noexcept {
  R_W_[0] = s.quat_WB.normalized().toRotationMatrix();
  p_W_[0] = s.p_WB;
  v_[0] = s.u.head<6>();
  c_[0].setZero();
  const int nb = tree_.num_bodies();
  for (int i = 1; i < nb; ++i) {
    const TreeBody& b = tree_.body(i);
    const int lam = b.parent;
    const double qd = s.u[5 + i];
    const Mat3 R_pi = joint_rotation(b.R_parent_joint, b.axis, axis_k_[i], s.q[i - 1]);
    X_[i].E = R_pi.transpose();
    X_[i].r = b.p_parent_joint;
    R_W_[i] = R_W_[lam].lazyProduct(R_pi);
    p_W_[i] = p_W_[lam] + R_W_[lam] * b.p_parent_joint;
    // v_i = X_i v_λ + S_i q̇_i and c_i = v_i ×m S_i q̇_i (RBDA Table 7.1); S_i = [axis; 0].
    Vec6& v = v_[i];
    v = X_[i].apply_motion(v_[lam]);
    const Vec3 w_joint = qd * b.axis;
    v.head<3>() += w_joint;
    c_[i].head<3>() = v.head<3>().cross(w_joint);
    c_[i].tail<3>() = v.tail<3>().cross(w_joint);
  }
}

void Dynamics::kinematics(const State& s) noexcept { forward_pass(s); }

void Dynamics::add_external_forces(std::span<const ExternalForce> f_ext,
                                   std::array<Vec6, kMaxBodies>& f) const noexcept {
  for (const ExternalForce& e : f_ext) {
    if (e.body < 0 || e.body >= tree_.num_bodies()) continue;
    const Mat3& R = R_W_[e.body];
    const Vec3 moment_W = (e.point_W - p_W_[e.body]).cross(e.force_W);
    f[e.body].head<3>() += R.transpose() * moment_W;
    f[e.body].tail<3>() += R.transpose() * e.force_W;
  }
}

void Dynamics::aba(const State& s, const GenVector& tau_gen, std::span<const ExternalForce> f_ext,
                   GenVector& udot) noexcept {
  forward_pass(s);
  aba_passes(s, tau_gen, f_ext, udot);
}

void Dynamics::aba_passes(const State& s, const GenVector& tau_gen, std::span<const ExternalForce> f_ext,
                          GenVector& udot) noexcept {
  (void)s;
  const int nb = tree_.num_bodies();
  std::array<Vec6, kMaxBodies>& fx = f_;
  for (int i = 0; i < nb; ++i) fx[i].setZero();
  add_external_forces(f_ext, fx);
  for (int i = 0; i < nb; ++i) {
    const Mat6& I = tree_.spatial_inertia(i);
    IA_[i] = I;
    pA_[i] = cross_force(v_[i], I * v_[i]) - fx[i];
  }
  for (int i = nb - 1; i >= 1; --i) {
    const int k = axis_k_[i];
    if (k >= 0) {  // S_i = e_k: U_i is a column of IA_i, D_i a diagonal entry
      U_[i] = IA_[i].col(k);
      D_[i] = IA_[i](k, k);
      uu_[i] = tau_gen[5 + i] - pA_[i][k];
    } else {
      U_[i] = IA_[i].leftCols<3>() * S_[i].head<3>();
      D_[i] = S_[i].head<3>().dot(U_[i].head<3>());
      uu_[i] = tau_gen[5 + i] - S_[i].head<3>().dot(pA_[i].head<3>());
    }
    const double inv_d = 1.0 / D_[i];
    const Mat6 Ia = IA_[i] - (inv_d * U_[i]) * U_[i].transpose();
    const Vec6 pa = pA_[i] + Ia.lazyProduct(c_[i]) + U_[i] * (uu_[i] * inv_d);
    const int lam = tree_.body(i).parent;
    IA_[lam] += X_[i].transform_inertia_to_parent(Ia);
    pA_[lam] += X_[i].apply_transpose_force(pa);
  }
  udot.resize(tree_.num_dofs());
  // Base: IA_0 a'_0 = f_base − pA_0 with a' = a − a_g, the acceleration relative to free fall (RBDA §9.5):
  // gravity then never enters the recursion, and a_g is added back to the base at the end.
  const Eigen::LLT<Mat6> llt(IA_[0]);
  a_[0] = llt.solve(Vec6(tau_gen.head<6>() - pA_[0]));
  for (int i = 1; i < nb; ++i) {
    const int lam = tree_.body(i).parent;
    const Vec6 a = X_[i].apply_motion(a_[lam]) + c_[i];
    const double qdd = (uu_[i] - U_[i].dot(a)) / D_[i];
    a_[i] = a + S_[i] * qdd;
    udot[5 + i] = qdd;
  }
  udot.head<3>() = a_[0].head<3>();
  udot.segment<3>(3) = a_[0].tail<3>() + R_W_[0].transpose() * options_.gravity_W;
}

void Dynamics::rnea(const State& s, const GenVector& udot, std::span<const ExternalForce> f_ext,
                    GenVector& tau_gen) noexcept {
  forward_pass(s);
  const int nb = tree_.num_bodies();
  std::array<Vec6, kMaxBodies> fx;
  for (int i = 0; i < nb; ++i) fx[i].setZero();
  add_external_forces(f_ext, fx);
  a_[0] = udot.head<6>();
  a_[0].tail<3>() -= R_W_[0].transpose() * options_.gravity_W;  // a' = a − a_g (as in aba)
  for (int i = 0; i < nb; ++i) {
    if (i > 0) a_[i] = X_[i].apply_motion(a_[tree_.body(i).parent]) + S_[i] * udot[5 + i] + c_[i];
    const Mat6& I = tree_.spatial_inertia(i);
    f_[i] = I * a_[i] + cross_force(v_[i], I * v_[i]) - fx[i];
  }
  tau_gen.resize(tree_.num_dofs());
  for (int i = nb - 1; i >= 1; --i) {
    tau_gen[5 + i] = S_[i].dot(f_[i]);
    f_[tree_.body(i).parent] += X_[i].apply_transpose_force(f_[i]);
  }
  tau_gen.head<6>() = f_[0];
}

void Dynamics::bias(const State& s, GenVector& h) noexcept {
  GenVector zero = GenVector::Zero(tree_.num_dofs());
  rnea(s, zero, {}, h);
}

void Dynamics::crba(const State& s, GenMatrix& M) noexcept {
  forward_pass(s);
  const int nb = tree_.num_bodies();
  const int n = tree_.num_dofs();
  std::array<Mat6, kMaxBodies>& Ic = IA_;
  for (int i = 0; i < nb; ++i) Ic[i] = tree_.spatial_inertia(i);
  for (int i = nb - 1; i >= 1; --i) Ic[tree_.body(i).parent] += X_[i].transform_inertia_to_parent(Ic[i]);
  M.setZero(n, n);
  M.topLeftCorner<6, 6>() = Ic[0];
  for (int i = 1; i < nb; ++i) {
    Vec6 F = Ic[i] * S_[i];
    M(5 + i, 5 + i) = S_[i].dot(F);
    int j = i;
    while (true) {
      F = X_[j].apply_transpose_force(F);
      j = tree_.body(j).parent;
      if (j == 0) {
        M.block<6, 1>(0, 5 + i) = F;
        M.block<1, 6>(5 + i, 0) = F.transpose();
        break;
      }
      M(5 + j, 5 + i) = S_[j].dot(F);
      M(5 + i, 5 + j) = M(5 + j, 5 + i);
    }
  }
}

void Dynamics::passive_torques(const State& s, JointVec& tau) const noexcept {
  const int nj = tree_.num_joints();
  tau.setZero(nj);
  for (int j = 0; j < nj; ++j) {
    const JointProperties& p = tree_.joint(j);
    const double q = s.q[j];
    const double qd = s.u[6 + j];
    if (options_.joint_damping) tau[j] -= p.damping * qd;
    if (options_.joint_friction && p.friction_Nm > 0.0)
      tau[j] -= p.friction_Nm * std::clamp(qd / options_.friction_velocity, -1.0, 1.0);
    if (options_.joint_limits) {
      const double k = options_.limit_stiffness;
      const double b = options_.limit_damping;
      if (q < p.lower) tau[j] += std::max(0.0, k * (p.lower - q) - b * qd);
      if (q > p.upper) tau[j] += std::min(0.0, k * (p.upper - q) - b * qd);
    }
  }
}

void Dynamics::accelerations(const State& s, const JointVec& tau_joint, std::span<const ExternalForce> f_ext,
                             GenVector& udot) noexcept {
  JointVec tau_passive;
  passive_torques(s, tau_passive);
  GenVector tau_gen(tree_.num_dofs());
  tau_gen.head<6>().setZero();
  tau_gen.tail(tree_.num_joints()) = tau_joint + tau_passive;
  aba(s, tau_gen, f_ext, udot);
}

void Dynamics::accelerations_after_kinematics(const State& s, const JointVec& tau_joint,
                                              std::span<const ExternalForce> f_ext, GenVector& udot) noexcept {
  JointVec tau_passive;
  passive_torques(s, tau_passive);
  GenVector tau_gen(tree_.num_dofs());
  tau_gen.head<6>().setZero();
  tau_gen.tail(tree_.num_joints()) = tau_joint + tau_passive;
  aba_passes(s, tau_gen, f_ext, udot);
}

double Dynamics::kinetic_energy(const State& s) noexcept {
  forward_pass(s);
  double e = 0.0;
  for (int i = 0; i < tree_.num_bodies(); ++i) e += 0.5 * v_[i].dot(tree_.spatial_inertia(i) * v_[i]);
  return e;
}

double Dynamics::potential_energy(const State& s) noexcept {
  forward_pass(s);
  double e = 0.0;
  for (int i = 0; i < tree_.num_bodies(); ++i) {
    const auto& in = tree_.body(i).inertia;
    e -= in.mass * options_.gravity_W.dot(p_W_[i] + R_W_[i] * in.com);
  }
  return e;
}

Vec6 Dynamics::momentum_W(const State& s) noexcept {
  forward_pass(s);
  Vec6 h = Vec6::Zero();
  for (int i = 0; i < tree_.num_bodies(); ++i)
    h += force_to_world(R_W_[i], p_W_[i], tree_.spatial_inertia(i) * v_[i]);
  return h;
}

Vec3 Dynamics::com_W(const State& s) noexcept {
  forward_pass(s);
  Vec3 mc = Vec3::Zero();
  for (int i = 0; i < tree_.num_bodies(); ++i) {
    const auto& in = tree_.body(i).inertia;
    mc += in.mass * (p_W_[i] + R_W_[i] * in.com);
  }
  return mc / tree_.total_mass();
}

Vec6 Dynamics::momentum_rate_W(const State& s, const GenVector& udot) noexcept {
  forward_pass(s);
  Vec6 hdot = Vec6::Zero();
  a_[0] = udot.head<6>();
  for (int i = 0; i < tree_.num_bodies(); ++i) {
    if (i > 0) a_[i] = X_[i].apply_motion(a_[tree_.body(i).parent]) + S_[i] * udot[5 + i] + c_[i];
    const Mat6& I = tree_.spatial_inertia(i);
    hdot += force_to_world(R_W_[i], p_W_[i], I * a_[i] + cross_force(v_[i], I * v_[i]));
  }
  return hdot;
}

Vec3 Dynamics::point_velocity_W(int i, const Vec3& point_W) const noexcept {
  const Vec3 w_W = R_W_[i] * v_[i].head<3>();
  return R_W_[i] * v_[i].tail<3>() + w_W.cross(point_W - p_W_[i]);
}

}  // namespace steepwalk::sim
