#include "steepwalk/sim/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace steepwalk::sim {
namespace {

std::string num(double v) {
  std::array<char, 40> buf{};
  std::snprintf(buf.data(), buf.size(), "%.17g", v);
  return buf.data();
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string lower(const char* s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The inertia is written already diagonalised (principal moments + the quaternion of the principal axes, from
// Eigen's symmetric eigensolver, accurate to round-off): MuJoCo diagonalises a fullinertia itself with an iterative
// solver whose tolerance leaves errors of ~1e-7 kg m² in M(q), too coarse for the 1e-9 cross-check.
void inertial(std::ostringstream& os, const model::RigidBodyInertia& in, const std::string& indent) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.inertia_com);
  Eigen::Matrix3d V = eig.eigenvectors();
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
  const Eigen::Quaterniond quat(V);
  const Eigen::Vector3d d = eig.eigenvalues();
  os << indent << "<inertial pos=\"" << vec(in.com) << "\" mass=\"" << num(in.mass) << "\" quat=\""
     << num(quat.w()) << " " << num(quat.x()) << " " << num(quat.y()) << " " << num(quat.z()) << "\" diaginertia=\""
     << vec(d) << "\"/>\n";
}

}  // namespace

std::string hyq_mjcf(const model::HyqModel& model, const MjcfOptions& o) {
  static constexpr std::array<const char*, 3> kLink{"hipassembly", "upperleg", "lowerleg"};
  static constexpr std::array<const char*, 3> kJoint{"haa", "hfe", "kfe"};
  std::ostringstream os;
  os << "<mujoco model=\"hyq_steepwalk\">\n";
  os << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  os << "  <option timestep=\"" << num(o.timestep_s) << "\" integrator=\"" << o.integrator << "\" gravity=\"0 0 "
     << num(o.gravity_z) << "\">\n";
  if (!o.contacts) os << "    <flag contact=\"disable\"/>\n";
  os << "  </option>\n";
  os << "  <worldbody>\n";
  if (o.collision_geometry) {
    if (o.groove_angle_rad > 0.0) {
      // Wall y > 0: the plane's z axis rotated about x by +θ is (0, −sin θ, cos θ); the other wall by −θ.
      const double half = 0.5 * o.groove_angle_rad;
      os << "    <geom name=\"wall_left\" type=\"plane\" size=\"0 0 1\" friction=\"1 0.005 0.0001\" quat=\""
         << num(std::cos(half)) << " " << num(std::sin(half)) << " 0 0\"/>\n";
      os << "    <geom name=\"wall_right\" type=\"plane\" size=\"0 0 1\" friction=\"1 0.005 0.0001\" quat=\""
         << num(std::cos(half)) << " " << num(-std::sin(half)) << " 0 0\"/>\n";
    } else {
      os << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" friction=\"1 0.005 0.0001\"/>\n";
    }
  }
  const auto bodies = model.bodies();
  os << "    <body name=\"trunk\" pos=\"0 0 0\">\n";
  os << "      <freejoint name=\"root\"/>\n";
  inertial(os, bodies[0].inertia, "      ");
  for (model::Leg leg : model::kAllLegs) {
    const std::string leg_name = lower(model::leg_name(leg));
    std::string indent = "      ";
    for (int j = 0; j < model::kJointsPerLeg; ++j) {
      const model::Body& b = bodies[model::body_index(leg, j)];
      const Eigen::Quaterniond quat(b.R_parent_joint);
      os << indent << "<body name=\"" << leg_name << "_" << kLink[j] << "\" pos=\"" << vec(b.p_parent_joint)
         << "\" quat=\"" << num(quat.w()) << " " << num(quat.x()) << " " << num(quat.y()) << " " << num(quat.z())
         << "\">\n";
      indent += "  ";
      const model::LegParameters& lp = model.parameters().legs[static_cast<int>(leg)];
      os << indent << "<joint name=\"" << leg_name << "_" << kJoint[j] << "_joint\" type=\"hinge\" axis=\""
         << vec(b.axis_joint) << "\" damping=\"" << num(o.joint_damping ? lp.damping[j] : 0.0) << "\"";
      if (o.joint_limits) {
        os << " limited=\"true\" range=\"" << num(model.joint_lower(leg)[j]) << " " << num(model.joint_upper(leg)[j])
           << "\"";
      } else {
        os << " limited=\"false\"";
      }
      os << "/>\n";
      inertial(os, b.inertia, indent);
      if (o.collision_geometry && j == 2) {
        os << indent << "<geom name=\"" << leg_name << "_foot\" type=\"sphere\" size=\""
           << num(model.foot_radius()) << "\" pos=\"" << vec(model.foot_offset(leg)) << "\"/>\n";
      }
    }
    for (int j = model::kJointsPerLeg - 1; j >= 0; --j) {
      indent.resize(indent.size() - 2);
      os << indent << "</body>\n";
    }
  }
  os << "    </body>\n";
  os << "  </worldbody>\n";
  os << "</mujoco>\n";
  return os.str();
}

}  // namespace steepwalk::sim
