// Simulator speed (SW-SIM-012; docs/performance.md): 1 ms control periods per wall-clock second of HyQ held by the stiff
// joint PD in the 50° groove with 4 foot contacts (μ = 1), our simulator next to MuJoCo 2.2 on an MJCF written from
// the same model (sim::hyq_mjcf: foot spheres, the two walls as planes, MuJoCo's default Newton solver and Euler
// integrator at 1 kHz), measured in the same run, alternating in rounds. Usage: bench_sim_groove [periods (default
// 20000)] [substeps (default: SimulatorOptions, 1)] [contact damping N s/m (default: ContactParameters, 300)]
// [rounds (default 10; must divide periods)].
#include <steepwalk/sim/mjcf.hpp>
#include <steepwalk/sim/simulator.hpp>

#include <mujoco/mujoco.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace sim = steepwalk::sim;
namespace model = steepwalk::model;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const long periods = argc > 1 ? std::atol(argv[1]) : 20000;
  const int substeps = argc > 2 ? std::atoi(argv[2]) : sim::SimulatorOptions{}.substeps;
  const double contact_damping = argc > 3 ? std::atof(argv[3]) : sim::ContactParameters{}.damping_normal;
  const int rounds = argc > 4 ? std::atoi(argv[4]) : 10;
  if (periods < 1 || substeps < 1 || rounds < 1 || periods % rounds != 0) {
    std::fprintf(stderr, "usage: bench_sim_groove [periods] [substeps] [contact damping] [rounds dividing periods]\n");
    return 2;
  }
  const long per_round = periods / rounds;
  const double theta = 50.0 * std::numbers::pi / 180.0;
  const double kp = 3000.0, kd = 30.0;
  const model::HyqModel m;

  // ---- ours ----
  sim::SimulatorOptions o;
  o.substeps = substeps;
  o.contact.damping_normal = o.contact.damping_tangential = contact_damping;
  o.contact.mu_static = o.contact.mu_kinetic = 1.0;
  sim::Simulator s(m, sim::Terrain::groove(theta), o);
  const sim::State start = s.state();
  const model::JointVector q_ref = start.q;
  sw_sensors z{};
  for (int j = 0; j < 12; ++j) z.q_rad[j] = q_ref[j];

  // ---- MuJoCo ----
  sim::MjcfOptions mo;
  mo.timestep_s = 1e-3;
  mo.integrator = "Euler";
  mo.contacts = true;
  mo.collision_geometry = true;
  mo.groove_angle_rad = theta;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("steepwalk_bench_hyq_" + std::to_string(getpid()) + ".xml");
  {
    std::ofstream out(path);
    out << sim::hyq_mjcf(m, mo);
  }
  std::array<char, 1000> err{};
  mjModel* mm = mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  std::filesystem::remove(path);
  if (mm == nullptr) {
    std::fprintf(stderr, "mj_loadXML: %s\n", err.data());
    return 1;
  }
  mjData* d = mj_makeData(mm);
  d->qpos[0] = start.p_WB.x();
  d->qpos[1] = start.p_WB.y();
  d->qpos[2] = start.p_WB.z();
  d->qpos[3] = 1.0;
  d->qpos[4] = d->qpos[5] = d->qpos[6] = 0.0;
  for (int j = 0; j < 12; ++j) d->qpos[7 + j] = q_ref[j];
  mj_forward(mm, d);

  // The two engines alternate in rounds of periods / rounds periods each, so that a change of machine load hits
  // both alike; the figures are medians over the rounds (and the ratio the median of the per-round ratios).
  std::vector<double> ours_rate, mj_rate, ratio;
  double ours_total = 0.0, mj_total = 0.0;
  for (int r = 0; r < rounds; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < per_round; ++k) {
      model::JointVector tau;
      for (int j = 0; j < 12; ++j) tau[j] = kp * (q_ref[j] - z.q_rad[j]) - kd * z.qd_rad_s[j];
      z = s.step(tau);
    }
    const auto t1 = std::chrono::steady_clock::now();
    for (long k = 0; k < per_round; ++k) {
      for (int j = 0; j < 12; ++j) d->qfrc_applied[6 + j] = kp * (q_ref[j] - d->qpos[7 + j]) - kd * d->qvel[6 + j];
      mj_step(mm, d);
    }
    const auto t2 = std::chrono::steady_clock::now();
    const double a = std::chrono::duration<double>(t1 - t0).count();
    const double b = std::chrono::duration<double>(t2 - t1).count();
    ours_total += a;
    mj_total += b;
    ours_rate.push_back(static_cast<double>(per_round) / a);
    mj_rate.push_back(static_cast<double>(per_round) / b);
    ratio.push_back(b / a);
  }
  int feet = 0;
  for (model::Leg leg : model::kAllLegs) feet += s.foot_in_contact(leg) ? 1 : 0;
  std::printf("steepwalk::sim  (%d substeps of %.0f us): %10.0f periods/s median of %d rounds  (%ld periods in %.3f s; "
              "feet in contact %d, base drop %.2e m)\n",
              o.substeps, 1e6 * o.control_period_s / o.substeps, median(ours_rate), rounds, periods, ours_total, feet,
              start.p_WB.z() - s.state().p_WB.z());
  std::printf("MuJoCo 2.2.2    (Euler, 1 ms, Newton)  : %10.0f periods/s median of %d rounds  (%ld periods in %.3f s; "
              "contacts %d, base drop %.2e m)\n",
              median(mj_rate), rounds, periods, mj_total, d->ncon, start.p_WB.z() - d->qpos[2]);
  std::printf("ratio steepwalk::sim / MuJoCo: %.2f (median of the per-round ratios; range %.2f - %.2f)\n", median(ratio),
              *std::min_element(ratio.begin(), ratio.end()), *std::max_element(ratio.begin(), ratio.end()));
  mj_deleteData(d);
  mj_deleteModel(mm);
  return 0;
}
