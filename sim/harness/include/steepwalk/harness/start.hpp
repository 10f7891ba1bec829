// steepwalk::harness start — the truth side of a run before the first tick: the terrain of the options, the stand
// pose on it and the actuator torques that hold that pose (so the first controller tick meets a robot that is
// already standing, as on the real robot "already inside the groove, with all four feet in contact", Sec. 4.2).
#pragma once

#include "steepwalk/harness/run.hpp"

#include <steepwalk/sim/simulator.hpp>

namespace steepwalk::harness {

using Mat3 = Eigen::Matrix3d;

/// The simulated terrain of the options (groove: 10 m long, apex on the x axis; slope-up: a plane through the
/// origin with normal (−sin θ, 0, cos θ)). @throws std::invalid_argument for an angle the terrain rejects.
sim::Terrain make_terrain(const RunOptions& options);

/// The outward normal of the terrain feature nearest p_W (unit, W); +z if there is none within 10 m.
Vec3 surface_normal_below(const sim::Terrain& terrain, const Vec3& p_W) noexcept;

/// Stand on a planar terrain with the base as level as the legs allow: base above the origin, feet at the default
/// pose's x and y placed by IK on the surface below, pressed preload_m into it; the base is tilted towards the
/// plane's own inclination by the smallest of 0, 1/100, …, 1 of it for which every foot has an IK solution within
/// the joint limits. Returns the base tilt used (rad), or −1 (simulator unchanged) if none works.
double reset_stand_level(sim::Simulator& simulator, double preload_m = 2e-3);

/// Joint torques (12, N m) that hold the current pose: each leg's gravity torque minus Jᵀ f with f the foot force
/// of a static stand (groove: along the wall normal, W / (4 cos θ); otherwise W / 4 vertical).
model::JointVector holding_torques(const sim::Simulator& simulator);

}  // namespace steepwalk::harness
