// steepwalk::harness certificate logs (SW-HARN-016): what the controller decided with, at full precision, so that
// verification/ can recheck it exactly after the run.
//
//  - plans.csv: one row per move-CoM target (sw_step_plan, written when its sequence changes): the stance contact
//    points, the target, and the margins the planner claims for it in the projected triangle and in the support
//    region, with the region's polygon. Numbers in %.17g (they read back bit for bit).
//  - grf.bin: every controlled tick's GRF QP record (sw_grf_record): the forces and the rows they were certified
//    against. Binary, little-endian, change-only for the rows:
//      header  8 bytes "SWGRF01\n"
//      'S' u8 leg, 14 doubles: normal[3], t1[3], t2[3], mu_row, f_min, f_max, kkt_tolerance, diamond (0/1) — a leg's
//          rows, written before a tick that uses them whenever any of them differs (bitwise) from the last written
//      'T' u32 tick, u8 certified, u8 leg mask (bit k: leg k is a contact), then 3 doubles (the force) per leg of the
//          mask in leg order
//    ≈ 100 bytes per tick (≈ 55 MB for the 50° groove walk of 550 s).
#pragma once

#include <steepwalk/steepwalk.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace steepwalk::harness {

/// Writes plans.csv. @throws std::invalid_argument when the file cannot be opened.
class PlanLog {
 public:
  explicit PlanLog(const std::string& path);
  ~PlanLog();
  PlanLog(const PlanLog&) = delete;
  PlanLog& operator=(const PlanLog&) = delete;
  /// Writes p when its sequence is new (> 0 and not the last written).
  void observe(double t_s, const sw_step_plan& p) noexcept;
  [[nodiscard]] static std::string header();

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t last_sequence_ = 0;
};

/// Writes grf.bin. @throws std::invalid_argument when the file cannot be opened.
class GrfLog {
 public:
  explicit GrfLog(const std::string& path);
  ~GrfLog();
  GrfLog(const GrfLog&) = delete;
  GrfLog& operator=(const GrfLog&) = delete;
  void observe(std::uint32_t tick, const sw_grf_record& g) noexcept;

 private:
  std::FILE* file_ = nullptr;
  std::array<std::array<double, 14>, 4> rows_{};
  std::array<bool, 4> have_rows_{};
};

/// Writes swings.csv (SW-HARN-017): every 5 ms of every swing, the true base pose and the controller's joint
/// references (the planned joint path of the swing leg) and the true joint angles, for the collision checks of
/// verification/. The first line names the terrain ("# terrain=<kind> angle_deg=<a> box_step=<x>,<length>,<width>,
/// <height>"), then the header.
/// @throws std::invalid_argument when the file cannot be opened.
class SwingLog {
 public:
  SwingLog(const std::string& path, const std::string& terrain, double angle_deg,
           const std::array<double, 4>& box_step = {0.0, 0.0, 0.0, 0.0});
  ~SwingLog();
  SwingLog(const SwingLog&) = delete;
  SwingLog& operator=(const SwingLog&) = delete;
  /// Called every tick; writes a row every 5 ms while phase is swing (and the first tick of each swing).
  void observe(double t_s, std::int32_t phase, std::int32_t swing_leg, const double (&base_pos_W)[3],
               const double (&base_rpy)[3], const double (&q_ref)[12], const double (&q)[12]) noexcept;
  [[nodiscard]] static std::string header();

 private:
  std::FILE* file_ = nullptr;
  std::int32_t leg_ = -1;
  double start_s_ = 0.0;
  double last_s_ = -1.0;
  int index_ = 0;  // swing number
};

/// One row of swings.csv.
struct SwingSample {
  int swing = 0;  ///< 0, 1, … in the order of the walk
  int leg = 0;
  double t_s = 0.0, tau_s = 0.0;  ///< time, and time since the swing began
  std::array<double, 3> base_pos_W{}, base_rpy{};
  std::array<double, 12> q_ref{}, q{};
};
struct SwingLogData {
  std::string terrain;
  double angle_deg = 0.0;
  std::array<double, 4> box_step{};  ///< x, length, width, height of a box-step terrain's box (m)
  std::vector<SwingSample> samples;
};
/// @throws std::invalid_argument naming the file and line when it is not a swings.csv.
SwingLogData read_swings(const std::string& path);

/// One row of plans.csv, read back.
struct PlanRow {
  std::uint64_t sequence = 0;
  double t_s = 0.0;
  int swing_leg = -1;
  std::array<int, 3> stance_leg{};
  std::array<std::array<double, 3>, 3> stance_p_W{};
  std::array<double, 3> com_target_W{};
  double stability_margin_m = 0.0;
  double triangle_margin_m = 0.0;
  double region_margin_m = 0.0;
  bool region_valid = false;
  std::vector<std::array<double, 2>> region_xy;
};
/// @throws std::invalid_argument naming the file and line when it is not a plans.csv.
std::vector<PlanRow> read_plans(const std::string& path);

/// The rows of one leg as logged.
struct GrfRows {
  std::array<double, 3> normal{}, t1{}, t2{};
  double mu_row = 0.0, f_min_N = 0.0, f_max_N = 0.0, kkt_tolerance = 0.0;
  bool diamond = false;
};
/// One tick of grf.bin with the rows in force for each of its legs.
struct GrfTick {
  std::uint32_t tick = 0;
  bool certified = false;
  std::uint8_t mask = 0;
  std::array<std::array<double, 3>, 4> force_W{};
  std::array<GrfRows, 4> rows{};
};
/// Calls f for every tick of the file; returns the number of ticks. @throws std::invalid_argument naming the file
/// and the byte offset when it is truncated or malformed (a tick whose leg has no rows yet included).
std::uint64_t read_grf_log(const std::string& path, const std::function<void(const GrfTick&)>& f);

}  // namespace steepwalk::harness
