// steepwalk::sim MJCF writer — HyQ as a MuJoCo model, generated from the same HyqModel the simulator uses, so the
// MuJoCo cross-check (tests/sim/sim_mujoco_test.cpp) and the speed comparison (bench/) compare one set of numbers.
// The library does not link MuJoCo; it only writes XML text (configuration time; it allocates).
#pragma once

#include <steepwalk/model/hyq_model.hpp>

#include <string>

namespace steepwalk::sim {

struct MjcfOptions {
  double timestep_s = 1.0e-3;
  /// "Euler" (MuJoCo's semi-implicit Euler with implicit damping) or "RK4".
  std::string integrator = "RK4";
  double gravity_z = -9.81;           ///< m/s²
  bool joint_damping = true;          ///< the model's damping (0.1 N m s/rad) on every hinge
  bool joint_limits = false;          ///< MuJoCo's soft limit constraints at the model's joint ranges
  bool contacts = false;              ///< false: <flag contact="disable"/>
  /// Foot spheres (radius from the model) on the lowerlegs and the ground, for the speed comparison: a plane
  /// z = 0, or with groove_angle_rad > 0 the two walls z = |y|·tan θ as planes (friction 1).
  bool collision_geometry = false;
  double groove_angle_rad = 0.0;
};

/// The MJCF XML of HyQ: a free-jointed trunk and 12 hinges whose frames, axes, masses, CoMs and full inertia
/// tensors are model.bodies() (each inertia written as principal moments + axes) (positions and quaternions printed with 17 significant digits).
[[nodiscard]] std::string hyq_mjcf(const model::HyqModel& model, const MjcfOptions& options = MjcfOptions{});

}  // namespace steepwalk::sim
