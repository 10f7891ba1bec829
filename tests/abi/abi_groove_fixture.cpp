// Writes the model data the C consumer test (abi_c_consumer.c) needs, because a C program cannot use the C++
// model: HyQ standing in the 50° groove at three base poses (nominal, 2 cm lower, 2 cm to the left, feet fixed in
// the world), with per pose the joint angles, each foot's Jacobian ∂p_contact/∂q_leg in W (R = I) and each leg's
// gravity torques, plus the mass, the wall normals and μ. Usage: abi_groove_fixture OUT_FILE
#include "control_test_support.hpp"

#include <cstdio>
#include <exception>

using namespace steepwalk;
using namespace steepwalk::control;

namespace {

void write_pose(std::FILE* f, const WholeBodyController& wbc, const ControlInput& in) {
  const model::HyqModel& m = wbc.model();
  for (int j = 0; j < 12; ++j) std::fprintf(f, "%.17g ", in.q[j]);
  std::fputc('\n', f);
  for (int leg = 0; leg < 4; ++leg) {
    const model::Leg l = static_cast<model::Leg>(leg);
    const auto J = m.contact_jacobian(l, in.q, in.R_WB, in.normal_W[static_cast<std::size_t>(leg)]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) std::fprintf(f, "%.17g ", J(r, 6 + 3 * leg + c));
    const Vec3 g = m.leg_gravity_torques(l, model::leg_joints(in.q, l), in.R_WB.transpose() * kGravityW);
    for (int j = 0; j < 3; ++j) std::fprintf(f, "%.17g ", g[j]);
    std::fputc('\n', f);
  }
}

// The same feet with the base moved by d (world frame): joint angles by IK.
ControlInput moved(const WholeBodyController& wbc, const ControlInput& in, const Vec3& d) {
  ControlInput out = in;
  out.base_pos_W += d;
  for (model::Leg l : model::kAllLegs) {
    const Vec3 foot_W = in.base_pos_W + wbc.model().foot_position(l, model::leg_joints(in.q, l));
    Vec3 q_leg;
    if (wbc.model().inverse_kinematics(l, foot_W - out.base_pos_W, q_leg) != model::HyqModel::IkStatus::kOk)
      throw std::runtime_error("abi_groove_fixture: IK failed for the moved base");
    model::set_leg_joints(out.q, l, q_leg);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_FILE\n", argv[0]);
    return 2;
  }
  try {
    const WholeBodyController wbc{steepwalk::test::default_config<steepwalk::control::ControllerConfig>(), steepwalk::test::hyq()};
    const ControlInput in = control::test::groove_input(wbc, 50.0 * std::numbers::pi / 180.0);
    std::FILE* f = std::fopen(argv[1], "w");
    if (f == nullptr) throw std::runtime_error(std::string("cannot write ") + argv[1]);
    std::fprintf(f, "%.17g %.17g\n", wbc.mass_kg(), 0.5);
    for (int leg = 0; leg < 4; ++leg) {
      const Vec3& n = in.normal_W[static_cast<std::size_t>(leg)];
      std::fprintf(f, "%.17g %.17g %.17g\n", n.x(), n.y(), n.z());
    }
    write_pose(f, wbc, in);
    write_pose(f, wbc, moved(wbc, in, Vec3(0.0, 0.0, -0.02)));
    write_pose(f, wbc, moved(wbc, in, Vec3(0.0, 0.02, 0.0)));
    std::fclose(f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "abi_groove_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
