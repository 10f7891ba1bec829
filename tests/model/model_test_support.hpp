// Shared pieces of the steepwalk::model tests: the reference data (shared/hyq/hyq_model.yaml, read at test time
// so the expected numbers come from the sourced file, never from the code under test) and RapidCheck generators.
#pragma once

#include <rapidcheck.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

#include "steepwalk/model/hyq_model.hpp"

namespace steepwalk::model::test {

/// hyq_model.yaml, from $STEEPWALK_SHARED_DIR (set by ctest) or the source tree's ../shared.
inline const YAML::Node& reference() {
  static const YAML::Node root = [] {
    const char* dir = std::getenv("STEEPWALK_SHARED_DIR");
    const std::string path = std::string(dir != nullptr ? dir : "../shared") + "/hyq/hyq_model.yaml";
    return YAML::LoadFile(path);
  }();
  return root;
}

inline Vec3 vec3(const YAML::Node& n) {
  if (!n.IsSequence() || n.size() != 3) throw std::runtime_error("reference: expected a 3-vector");
  return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
}

/// Inertia tensor from a node with ixx … iyz (URDF convention).
inline Mat3 inertia(const YAML::Node& n) {
  Mat3 m;
  m << n["ixx"].as<double>(), n["ixy"].as<double>(), n["ixz"].as<double>(),  //
      n["ixy"].as<double>(), n["iyy"].as<double>(), n["iyz"].as<double>(),   //
      n["ixz"].as<double>(), n["iyz"].as<double>(), n["izz"].as<double>();
  return m;
}

/// Lower-case URDF prefix of a leg ("lf", ...).
inline std::string urdf_prefix(Leg leg) {
  std::string s = leg_name(leg);
  for (char& c : s) c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// The default standing pose straight from the reference (standing.default_pose).
inline JointVector reference_default_pose() {
  JointVector q;
  for (Leg leg : kAllLegs) set_leg_joints(q, leg, vec3(reference()["standing"]["default_pose"][urdf_prefix(leg)]));
  return q;
}

// ---- RapidCheck generators ----

/// Uniform double in [lo, hi] on a grid of 2^20 steps (RapidCheck has no ranged double generator).
inline double gen_uniform(double lo, double hi) {
  constexpr int kSteps = 1 << 20;
  const int k = *rc::gen::inRange(0, kSteps + 1);
  return lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(kSteps);
}

inline Leg gen_leg() { return static_cast<Leg>(*rc::gen::inRange(0, kNumLegs)); }

/// Joint angles within the limits shrunk by margin (rad) on each side.
inline Vec3 gen_leg_joints(const HyqModel& model, Leg leg, double margin = 0.0) {
  const Vec3 lo = model.joint_lower(leg);
  const Vec3 hi = model.joint_upper(leg);
  return Vec3(gen_uniform(lo[0] + margin, hi[0] - margin), gen_uniform(lo[1] + margin, hi[1] - margin),
              gen_uniform(lo[2] + margin, hi[2] - margin));
}

inline JointVector gen_joint_vector(const HyqModel& model) {
  JointVector q;
  for (Leg leg : kAllLegs) set_leg_joints(q, leg, gen_leg_joints(model, leg));
  return q;
}

/// Unit vector, uniform over the sphere (Archimedes: z uniform in [−1, 1], azimuth uniform).
inline Vec3 gen_unit_vector() {
  const double z = gen_uniform(-1.0, 1.0);
  const double phi = gen_uniform(-std::numbers::pi, std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

/// Rotation from a random axis and angle in [−π, π].
inline Mat3 gen_rotation() {
  return rotation_about_axis(gen_unit_vector(), gen_uniform(-std::numbers::pi, std::numbers::pi));
}

}  // namespace steepwalk::model::test
