// fuzz_abi: bytes → a sequence of C-ABI calls (include/steepwalk/steepwalk.h) on one controller, with the ABI's
// documented semantics checked after every call.
//
// Input: a sequence of operations, each one opcode byte followed by its arguments (docs/fuzzing.md has the table):
// terrain (valid, tilted, per-leg, zero, non-unit, NaN normals; μ zero/negative/NaN), walk (fuzzed distances), a
// burst of ticks from the standing frame, ticks with fuzzed sensor fields (NaN, ±inf, huge, offsets; for one tick
// or from now on), sensor time going backwards/stalling/jumping, e-stop, clearing faults, telemetry, counters,
// NULL pointers, the name functions. Sensor frames start from the model's standing frame: the default pose,
// identity orientation, specific force (0, 0, 9.81) and the joint torques that hold a quarter of the weight on
// each foot, τ = g_leg(q) − Jᵀf (Sec. 4.1 run backwards).
//
// Invariants (SW-FUZZ-020 … 029): nothing crashes (ASan/UBSan); every return value is a defined sw_status; when out
// is not NULL every field of sw_command is overwritten (it is pre-filled with a sentinel) with sane values: the
// status equals the return value, a defined phase, swing_leg in -1..3, only defined fault bits, finite torques with
// |τ| ≤ 150 N m; SW_ERR_NOT_READY until sw_set_terrain succeeds and SW_FAULT_NOT_READY exactly then; SW_SAFE_STOP
// exactly when the DAMPING or LATCHED bit is set; DAMPING ⇒ SW_PHASE_SAFE; a successful sw_estop latches the safe
// stop until sw_clear_faults succeeds; SW_ERR_INVALID_ARGUMENT ⇒ SW_FAULT_INVALID_INPUT; invalid terrains are
// rejected; the counters are monotonic and equal to the calls made here.
#include "fuzz_support.hpp"

#include <steepwalk/steepwalk.h>
#include <steepwalk/model/hyq_model.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace {

using steepwalk::fuzz::all_finite;
using steepwalk::fuzz::ByteReader;
using steepwalk::fuzz::kInf;
using steepwalk::fuzz::kNaN;

constexpr double kTorqueBoundNm = 150.0;  // HyQ's URDF effort limit: no command may exceed it
constexpr double kDt = 1e-3;              // 1 kHz
constexpr int kMaxOps = 200;
constexpr std::uint64_t kMaxTicks = 1200;  // per input: about a second under ASan on this machine, under load
constexpr int kFieldCount = 47;            // time, q[12], qd[12], tau[12], quat[4], gyro[3], acc[3]
constexpr std::uint32_t kDefinedFaults = (1u << SW_NUM_FAULT_BITS) - 1u;

// The standing frame, computed once from the model.
struct Standing {
  sw_sensors frame{};
};

const Standing& standing() {
  static const Standing s = [] {
    Standing st;
    const steepwalk::model::HyqModel model;
    const steepwalk::model::JointVector q = model.parameters().default_pose;
    const steepwalk::model::Vec3 gravity_B = steepwalk::model::HyqModel::standard_gravity_W();
    const steepwalk::model::Vec3 f_W(0.0, 0.0, model.total_mass() * steepwalk::model::kStandardGravity / 4.0);
    for (const steepwalk::model::Leg leg : steepwalk::model::kAllLegs) {
      const steepwalk::model::Vec3 q_leg = steepwalk::model::leg_joints(q, leg);
      const steepwalk::model::Vec3 tau =
          model.leg_gravity_torques(leg, q_leg, gravity_B) - model.foot_jacobian(leg, q_leg).transpose() * f_W;
      for (int j = 0; j < 3; ++j) {
        const int k = steepwalk::model::joint_index(leg, j);
        st.frame.q_rad[k] = q(k);
        st.frame.tau_Nm[k] = tau(j);
      }
    }
    st.frame.base_quat_wxyz[0] = 1.0;
    st.frame.base_acc_B[2] = steepwalk::model::kStandardGravity;
    return st;
  }();
  return s;
}

// SW_FUZZ_VERBOSE=1: a line on stderr whenever the status or the fault bits change (for reading an artifact).
bool verbose() {
  static const bool v = std::getenv("SW_FUZZ_VERBOSE") != nullptr;
  return v;
}

double* field(sw_sensors& s, int k) {
  if (k == 0) return &s.time_s;
  if (k <= 12) return &s.q_rad[k - 1];
  if (k <= 24) return &s.qd_rad_s[k - 13];
  if (k <= 36) return &s.tau_Nm[k - 25];
  if (k <= 40) return &s.base_quat_wxyz[k - 37];
  if (k <= 43) return &s.base_gyro_B[k - 41];
  return &s.base_acc_B[k - 44];
}

// A corrupted value for a sensor field (or a plausible offset from the current one).
double corrupt(ByteReader& in, double current) {
  switch (in.u8() % 12u) {
    case 0:
      return kNaN;
    case 1:
      return kInf;
    case 2:
      return -kInf;
    case 3:
      return 1e300;
    case 4:
      return -1e300;
    case 5:
      return 0.0;
    case 6:
      return current + 0.01 * in.unit();
    case 7:
      return current + 0.5 * in.unit();
    case 8:
      return -current;
    case 9:
      return current + 10.0 * in.unit();
    case 10:
      return in.raw_double();
    default:
      return 1e-310;
  }
}

double mu_value(ByteReader& in) {
  const std::uint8_t sel = in.u8();
  if (sel < 200) return 0.1 + 1.4 * in.fraction();
  static constexpr std::array<double, 10> kSpecial = {0.0, -0.5, kNaN, kInf, 1e300, 1e-300, -0.0, 10.0, 10.5, -kInf};
  return kSpecial[in.u8() % kSpecial.size()];
}

// What the fuzzer expects the controller's counters to be.
struct Expected {
  std::uint64_t steps = 0, ok = 0, degraded = 0, safe_stop = 0, invalid = 0, not_ready = 0, terrain_rejected = 0;
  std::array<std::uint64_t, SW_NUM_FAULT_BITS> fault_ticks{};
  std::uint64_t steps_without_out = 0;            // their fault bits are unseen
  std::uint64_t qp_solves = 0, qp_fallbacks = 0;  // last seen (monotonic)
};

class Session {
 public:
  explicit Session(ByteReader& in) : in_(in) {}
  ~Session() { sw_destroy(c_); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void run() {
    char error[128];
    std::memset(error, 'x', sizeof error);
    const std::uint8_t create_flags = in_.u8();
    if (create_flags & 1u) {
      // A configuration file that does not exist: NULL and a message, never a crash.
      sw_controller* bad = sw_create("/nonexistent/steepwalk-fuzz.yaml", error, sizeof error);
      SW_FUZZ_CHECK(bad == nullptr, "sw_create with a missing file returned a controller");
      SW_FUZZ_CHECK(std::memchr(error, '\0', sizeof error) != nullptr && error[0] != '\0',
                    "sw_create failed without a NUL-terminated message");
      sw_destroy(bad);
    }
    c_ = (create_flags & 2u) ? sw_create(nullptr, nullptr, 0) : sw_create(nullptr, error, sizeof error);
    SW_FUZZ_CHECK(c_ != nullptr, "sw_create(NULL) failed: %s", (create_flags & 2u) ? "(no buffer)" : error);
    SW_FUZZ_CHECK(sw_abi_version() == SW_ABI_VERSION, "sw_abi_version() = %d", sw_abi_version());
    frame_ = standing().frame;
    frame_.time_s = (create_flags & 4u) ? 1000.0 : 0.0;
    for (int op = 0; op < kMaxOps && !in_.exhausted(); ++op) dispatch(in_.u8());
    check_counters();
  }

 private:
  static bool defined_status(int32_t rc) {
    return rc == SW_OK || rc == SW_DEGRADED || rc == SW_SAFE_STOP || rc == SW_ERR_INVALID_ARGUMENT ||
           rc == SW_ERR_NOT_READY;
  }

  void dispatch(std::uint8_t op) {
    switch (op % 14u) {
      case 0:
        return set_terrain();
      case 1:
        return walk();
      case 2: {
        // 1..64 ticks, or a long burst past the safety monitor's default recovery (recover_ticks = 500).
        const std::uint8_t b = in_.u8();
        return burst(b < 192 ? 1u + b % 64u : 520u);
      }
      case 3:
        return mutate_and_step();
      case 4:
        return time_fault();
      case 5:
        return estop();
      case 6:
        return clear_faults();
      case 7:
        return telemetry();
      case 8:
        return telemetry_ext();
      case 9:
        return check_counters();
      case 10:
        return null_step();
      case 11:
        return names();
      case 12:
        return restore_frame();
      default:
        return tilt_and_step();
    }
  }

  // ---- terrain ----
  void set_terrain() {
    const std::uint8_t mode = in_.u8() % 8u;
    sw_terrain t{};
    for (auto& nrm : t.normal_W) nrm[2] = 1.0;
    t.mu = mu_value(in_);
    bool must_reject = !(std::isfinite(t.mu) && t.mu > 0.0);
    switch (mode) {
      case 1: {  // one tilted unit normal for all legs (up to ~60°)
        const double roll = 1.05 * in_.unit(), pitch = 1.05 * in_.unit();
        const double nx = std::sin(pitch) * std::cos(roll), ny = -std::sin(roll), nz = std::cos(pitch) * std::cos(roll);
        for (auto& nrm : t.normal_W) nrm[0] = nx, nrm[1] = ny, nrm[2] = nz;
        break;
      }
      case 2:  // per-leg directions, any orientation (even downwards), normalised
        for (auto& nrm : t.normal_W) {
          double v[3] = {in_.unit(), in_.unit(), in_.unit()};
          const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          if (len > 1e-3) {
            for (int k = 0; k < 3; ++k) nrm[k] = v[k] / len;
          }
        }
        break;
      case 3: {  // a zero normal
        double* nrm = t.normal_W[in_.u8() % 4u];
        nrm[0] = nrm[1] = nrm[2] = 0.0;
        must_reject = true;
        break;
      }
      case 4: {  // non-unit: tiny to gross scale errors
        const double scale = 1.0 + std::pow(10.0, -static_cast<double>(in_.u8() % 10u)) * in_.unit();
        double* nrm = t.normal_W[in_.u8() % 4u];
        for (int k = 0; k < 3; ++k) nrm[k] *= scale;
        break;
      }
      case 5: {  // non-finite component
        t.normal_W[in_.u8() % 4u][in_.u8() % 3u] = (in_.u8() & 1u) ? kNaN : -kInf;
        must_reject = true;
        break;
      }
      default:
        break;
    }
    const std::uint8_t pointers = in_.u8();
    if ((pointers & 15u) == 15u) {
      const int32_t rc = sw_set_terrain(nullptr, &t);
      SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_set_terrain(NULL, t) returned %d", rc);
      return;
    }
    const bool null_t = mode == 7;
    const int32_t rc = sw_set_terrain(c_, null_t ? nullptr : &t);
    SW_FUZZ_CHECK(defined_status(rc), "sw_set_terrain returned %d", rc);
    if (null_t || must_reject) {
      SW_FUZZ_CHECK(rc != SW_OK, "sw_set_terrain accepted an invalid terrain (mode %d, mu %g)", mode, t.mu);
    }
    if (rc == SW_OK) {
      ready_ = true;
    } else if (rc < 0) {
      ++expected_.terrain_rejected;
    }
  }

  void walk() {
    double d = 0.0;
    switch (in_.u8() % 6u) {
      case 0:
        d = 2.0 * in_.fraction();
        break;
      case 1:
        d = 0.0;
        break;
      case 2:
        d = -1.0 * in_.fraction() - 1e-9;
        break;
      case 3:
        d = kNaN;
        break;
      case 4:
        d = (in_.u8() & 1u) ? kInf : -kInf;
        break;
      default:
        d = 1e300;
        break;
    }
    if ((in_.u8() & 15u) == 15u) {
      const int32_t rc = sw_walk(nullptr, d);
      SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_walk(NULL) returned %d", rc);
      return;
    }
    const int32_t rc = sw_walk(c_, d);
    SW_FUZZ_CHECK(defined_status(rc), "sw_walk returned %d", rc);
    if (!std::isfinite(d) || d < 0.0) SW_FUZZ_CHECK(rc < 0, "sw_walk(%g) returned %d", d, rc);
  }

  // ---- ticks ----
  void burst(unsigned ticks) {
    for (unsigned i = 0; i < ticks && expected_.steps < kMaxTicks; ++i) {
      frame_.time_s += kDt;
      step(&frame_, true);
    }
  }

  void mutate_and_step() {
    const unsigned count = 1 + in_.u8() % 4u;
    const bool persistent = (in_.u8() & 1u) != 0;
    sw_sensors s = frame_;
    s.time_s += kDt;
    for (unsigned i = 0; i < count; ++i) {
      const int k = 1 + in_.u8() % (kFieldCount - 1);  // time has its own operation
      double* f = field(s, k);
      *f = corrupt(in_, *f);
    }
    if (persistent) frame_ = s;
    frame_.time_s = s.time_s;
    step(&s, true);
    burst(in_.u8() % 16u);
  }

  void time_fault() {
    switch (in_.u8() % 5u) {
      case 0:
        frame_.time_s -= kDt * (1 + in_.u8());
        break;  // backwards
      case 1:
        break;  // stale (same time again)
      case 2:
        frame_.time_s += 0.001 * (1 + in_.u16());
        break;   // a gap
      case 3: {  // non-finite time for one tick; time itself carries on
        sw_sensors s = frame_;
        s.time_s = (in_.u8() & 1u) ? kNaN : kInf;
        step(&s, true);
        return;
      }
      default:
        frame_.time_s += kDt * 0.5;
        break;  // not quite 1 kHz
    }
    step(&frame_, true);
  }

  void tilt_and_step() {
    // Base orientation about x and y (up to ~±40°) and the specific force rotated with it: a consistent IMU frame.
    const double roll = 0.7 * in_.unit(), pitch = 0.7 * in_.unit();
    const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
    frame_.base_quat_wxyz[0] = cr * cp;
    frame_.base_quat_wxyz[1] = sr * cp;
    frame_.base_quat_wxyz[2] = cr * sp;
    frame_.base_quat_wxyz[3] = -sr * sp;
    // R = Ry(pitch)·Rx(roll) (w, x, y, z above); specific force in B = Rᵀ(0, 0, g).
    const double g = steepwalk::model::kStandardGravity;
    frame_.base_acc_B[0] = -std::sin(pitch) * g;
    frame_.base_acc_B[1] = std::sin(roll) * std::cos(pitch) * g;
    frame_.base_acc_B[2] = std::cos(roll) * std::cos(pitch) * g;
    burst(1 + in_.u8() % 32u);
  }

  void restore_frame() {
    const double t = frame_.time_s;
    frame_ = standing().frame;
    frame_.time_s = t;
  }

  void null_step() {
    sw_command out;
    switch (in_.u8() % 4u) {
      case 0: {  // s NULL
        prefill(out);
        const int32_t rc = sw_step(c_, nullptr, &out);
        check_step(rc, nullptr, &out);
        break;
      }
      case 1:  // out NULL
        frame_.time_s += kDt;
        check_step(sw_step(c_, &frame_, nullptr), &frame_, nullptr);
        break;
      case 2:
        check_step(sw_step(c_, nullptr, nullptr), nullptr, nullptr);
        break;
      default: {  // controller NULL: nothing counted
        prefill(out);
        const int32_t rc = sw_step(nullptr, &frame_, &out);
        SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_step(NULL, ...) returned %d", rc);
        check_command(rc, out);
        break;
      }
    }
  }

  static void prefill(sw_command& out) {
    // A signalling-NaN pattern in the torques and undefined values elsewhere: any field left unwritten shows.
    std::memset(&out, 0x7f, sizeof out);
    out.status = 0x5a5a5a5a;
    out.phase = 0x5a5a5a5a;
    out.swing_leg = 0x5a5a5a5a;
    out.faults = 0xa5a5a5a5u;
  }

  static void check_command(int32_t rc, const sw_command& out) {
    SW_FUZZ_CHECK(out.status == rc, "sw_command.status %d but sw_step returned %d", out.status, rc);
    SW_FUZZ_CHECK(out.phase >= SW_PHASE_STAND && out.phase <= SW_PHASE_SAFE, "sw_command.phase %d", out.phase);
    SW_FUZZ_CHECK(out.swing_leg >= -1 && out.swing_leg <= 3, "sw_command.swing_leg %d", out.swing_leg);
    SW_FUZZ_CHECK((out.faults & ~kDefinedFaults) == 0, "sw_command.faults 0x%x has undefined bits", out.faults);
    for (int j = 0; j < 12; ++j) {
      SW_FUZZ_CHECK(std::isfinite(out.tau_Nm[j]) && std::abs(out.tau_Nm[j]) <= kTorqueBoundNm,
                    "tau[%d] = %g (status %d, faults 0x%x)", j, out.tau_Nm[j], rc, out.faults);
    }
  }

  void step(const sw_sensors* s, bool with_out) {
    sw_command out;
    prefill(out);
    const int32_t rc = sw_step(c_, s, with_out ? &out : nullptr);
    check_step(rc, s, with_out ? &out : nullptr);
  }

  void check_step(int32_t rc, const sw_sensors* s, const sw_command* out) {
    SW_FUZZ_CHECK(defined_status(rc), "sw_step returned %d", rc);
    ++expected_.steps;
    switch (rc) {
      case SW_OK:
        ++expected_.ok;
        break;
      case SW_DEGRADED:
        ++expected_.degraded;
        break;
      case SW_SAFE_STOP:
        ++expected_.safe_stop;
        break;
      case SW_ERR_INVALID_ARGUMENT:
        ++expected_.invalid;
        break;
      default:
        ++expected_.not_ready;
        break;
    }
    if (!ready_) {
      // A NULL argument may be reported as such instead (the header leaves the order of the two checks open).
      if (s != nullptr && out != nullptr) {
        SW_FUZZ_CHECK(rc == SW_ERR_NOT_READY, "sw_step before a successful sw_set_terrain returned %d", rc);
      } else {
        SW_FUZZ_CHECK(rc == SW_ERR_NOT_READY || rc == SW_ERR_INVALID_ARGUMENT,
                      "sw_step(s or out = NULL) before sw_set_terrain returned %d", rc);
      }
    } else {
      SW_FUZZ_CHECK(rc != SW_ERR_NOT_READY, "sw_step after a successful sw_set_terrain returned SW_ERR_NOT_READY");
      if (s == nullptr) SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_step(s = NULL) returned %d", rc);
      if (estopped_ && rc != SW_ERR_INVALID_ARGUMENT) {
        SW_FUZZ_CHECK(rc == SW_SAFE_STOP, "sw_step after sw_estop returned %d", rc);
      }
    }
    if (out == nullptr) {
      ++expected_.steps_without_out;
      return;
    }
    check_command(rc, *out);
    if (verbose() && (rc != last_rc_ || out->faults != last_faults_)) {
      std::fprintf(stderr, "[tick %llu t=%g] status %s phase %d faults 0x%05x\n",
                   static_cast<unsigned long long>(expected_.steps), s != nullptr ? s->time_s : -1.0,
                   sw_status_name(rc), out->phase, out->faults);
      last_rc_ = rc;
      last_faults_ = out->faults;
    }
    for (int k = 0; k < SW_NUM_FAULT_BITS; ++k) {
      if (out->faults & (1u << k)) ++expected_.fault_ticks[static_cast<std::size_t>(k)];
    }
    const bool not_ready_bit = (out->faults & SW_FAULT_NOT_READY) != 0;
    if (s != nullptr || ready_) {
      SW_FUZZ_CHECK(not_ready_bit == !ready_, "SW_FAULT_NOT_READY = %d but ready = %d (status %d)",
                    not_ready_bit ? 1 : 0, ready_ ? 1 : 0, rc);
    }
    const bool safe_bits = (out->faults & (SW_FAULT_DAMPING | SW_FAULT_LATCHED)) != 0;
    if (rc >= 0) {
      SW_FUZZ_CHECK((rc == SW_SAFE_STOP) == safe_bits, "status %d with faults 0x%x (SAFE_STOP ⇔ DAMPING|LATCHED)", rc,
                    out->faults);
    }
    if (rc >= 0 && (out->faults & SW_FAULT_DAMPING)) {
      // (Before sw_set_terrain the damping torques come with SW_ERR_NOT_READY and the stand phase.)
      SW_FUZZ_CHECK(out->phase == SW_PHASE_SAFE, "DAMPING with status %d and phase %d", rc, out->phase);
    }
    if (rc == SW_ERR_INVALID_ARGUMENT) {
      SW_FUZZ_CHECK((out->faults & SW_FAULT_INVALID_INPUT) != 0, "SW_ERR_INVALID_ARGUMENT without INVALID_INPUT (0x%x)",
                    out->faults);
    }
    if (ready_ && estopped_ && rc == SW_SAFE_STOP) {
      SW_FUZZ_CHECK((out->faults & SW_FAULT_LATCHED) && (out->faults & SW_FAULT_ESTOP),
                    "after sw_estop: faults 0x%x lack LATCHED|ESTOP", out->faults);
    }
  }

  // ---- the other calls ----
  void estop() {
    if ((in_.u8() & 15u) == 15u) {
      SW_FUZZ_CHECK(sw_estop(nullptr) == SW_ERR_INVALID_ARGUMENT, "sw_estop(NULL)");
      return;
    }
    const int32_t rc = sw_estop(c_);
    SW_FUZZ_CHECK(rc == SW_OK, "sw_estop returned %d", rc);
    estopped_ = true;
  }

  void clear_faults() {
    if ((in_.u8() & 15u) == 15u) {
      SW_FUZZ_CHECK(sw_clear_faults(nullptr) == SW_ERR_INVALID_ARGUMENT, "sw_clear_faults(NULL)");
      return;
    }
    const int32_t rc = sw_clear_faults(c_);
    SW_FUZZ_CHECK(rc == SW_OK || rc == SW_ERR_NOT_READY, "sw_clear_faults returned %d", rc);
    if (rc == SW_OK) estopped_ = false;
  }

  void telemetry() {
    const std::uint8_t mode = in_.u8() % 8u;
    sw_telemetry t;
    std::memset(&t, 0x7f, sizeof t);
    const int32_t rc = sw_get_telemetry(mode == 0 ? nullptr : c_, mode == 1 ? nullptr : &t);
    if (mode <= 1) {
      SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_get_telemetry with NULL returned %d", rc);
      return;
    }
    SW_FUZZ_CHECK(rc == SW_OK, "sw_get_telemetry returned %d", rc);
    const double* d[] = {t.base_pos_W,       t.base_vel_W,       t.com_des_W,         &t.grf_des_W[0][0],
                         &t.grf_est_W[0][0], &t.qp_kkt_residual, &t.distance_walked_m};
    const std::size_t len[] = {3, 3, 3, 12, 12, 1, 1};
    for (std::size_t i = 0; i < 7; ++i) {
      SW_FUZZ_CHECK(all_finite(d[i], len[i]), "sw_telemetry field %zu not finite (or not written)", i);
    }
    SW_FUZZ_CHECK(t.qp_iterations >= 0 && t.qp_iterations != 0x7f7f7f7f, "sw_telemetry.qp_iterations %d",
                  t.qp_iterations);
  }

  void telemetry_ext() {
    const std::uint8_t mode = in_.u8() % 8u;
    sw_telemetry_ext t;
    std::memset(&t, 0x7f, sizeof t);
    const int32_t rc = sw_get_telemetry_ext(mode == 0 ? nullptr : c_, mode == 1 ? nullptr : &t);
    if (mode <= 1) {
      SW_FUZZ_CHECK(rc == SW_ERR_INVALID_ARGUMENT, "sw_get_telemetry_ext with NULL returned %d", rc);
      return;
    }
    SW_FUZZ_CHECK(rc == SW_OK, "sw_get_telemetry_ext returned %d", rc);
    for (int k = 0; k < 4; ++k) {
      SW_FUZZ_CHECK(t.contact_est[k] == 0 || t.contact_est[k] == 1, "contact_est[%d] = %d", k, t.contact_est[k]);
      SW_FUZZ_CHECK(t.stance[k] == 0 || t.stance[k] == 1, "stance[%d] = %d", k, t.stance[k]);
    }
    SW_FUZZ_CHECK(all_finite(t.tau_ff_Nm, 12) && all_finite(t.tau_pd_Nm, 12) && all_finite(t.tau_max_Nm, 12),
                  "sw_telemetry_ext torques not finite");
    for (int j = 0; j < 12; ++j) {
      SW_FUZZ_CHECK(t.tau_max_Nm[j] >= 0.0 && t.tau_max_Nm[j] <= kTorqueBoundNm, "tau_max[%d] = %g", j,
                    t.tau_max_Nm[j]);
    }
  }

  void check_counters() {
    sw_counters k;
    std::memset(&k, 0xff, sizeof k);
    const std::uint8_t mode = in_.u8() % 16u;
    if (mode == 0) {
      SW_FUZZ_CHECK(sw_get_counters(nullptr, &k) == SW_ERR_INVALID_ARGUMENT, "sw_get_counters(NULL, out)");
    }
    if (mode == 1) SW_FUZZ_CHECK(sw_get_counters(c_, nullptr) == SW_ERR_INVALID_ARGUMENT, "sw_get_counters(c, NULL)");
    const int32_t rc = sw_get_counters(c_, &k);
    SW_FUZZ_CHECK(rc == SW_OK, "sw_get_counters returned %d", rc);
    const Expected& e = expected_;
    SW_FUZZ_CHECK(k.steps == e.steps, "counters.steps %llu, calls %llu", static_cast<unsigned long long>(k.steps),
                  static_cast<unsigned long long>(e.steps));
    SW_FUZZ_CHECK(k.status_ok == e.ok && k.status_degraded == e.degraded && k.status_safe_stop == e.safe_stop &&
                      k.status_invalid_argument == e.invalid && k.status_not_ready == e.not_ready,
                  "status counters (%llu %llu %llu %llu %llu) vs returns seen (%llu %llu %llu %llu %llu)",
                  static_cast<unsigned long long>(k.status_ok), static_cast<unsigned long long>(k.status_degraded),
                  static_cast<unsigned long long>(k.status_safe_stop),
                  static_cast<unsigned long long>(k.status_invalid_argument),
                  static_cast<unsigned long long>(k.status_not_ready), static_cast<unsigned long long>(e.ok),
                  static_cast<unsigned long long>(e.degraded), static_cast<unsigned long long>(e.safe_stop),
                  static_cast<unsigned long long>(e.invalid), static_cast<unsigned long long>(e.not_ready));
    SW_FUZZ_CHECK(k.terrain_rejected == e.terrain_rejected, "counters.terrain_rejected %llu, rejections seen %llu",
                  static_cast<unsigned long long>(k.terrain_rejected),
                  static_cast<unsigned long long>(e.terrain_rejected));
    for (int b = 0; b < SW_NUM_FAULT_BITS; ++b) {
      const std::uint64_t seen = e.fault_ticks[static_cast<std::size_t>(b)];
      const std::uint64_t got = k.fault_ticks[b];
      SW_FUZZ_CHECK(got >= seen && got <= seen + e.steps_without_out,
                    "fault_ticks[%d] = %llu, seen %llu (+ up to %llu ticks without out)", b,
                    static_cast<unsigned long long>(got), static_cast<unsigned long long>(seen),
                    static_cast<unsigned long long>(e.steps_without_out));
    }
    SW_FUZZ_CHECK(k.qp_solves >= expected_.qp_solves && k.qp_fallbacks >= expected_.qp_fallbacks,
                  "qp counters went backwards");
    SW_FUZZ_CHECK(k.qp_solves <= k.steps && k.qp_fallbacks <= k.steps, "qp counters exceed the ticks");
    expected_.qp_solves = k.qp_solves;
    expected_.qp_fallbacks = k.qp_fallbacks;
  }

  void names() {
    const auto code = static_cast<int32_t>(static_cast<std::int8_t>(in_.u8()));
    const std::uint32_t bit = (in_.u8() & 1u) ? (1u << (in_.u8() % 32u)) : static_cast<std::uint32_t>(in_.u16());
    const char* const s[] = {sw_status_name(code), sw_phase_name(code), sw_fault_name(bit)};
    for (const char* p : s) {
      SW_FUZZ_CHECK(p != nullptr && strnlen(p, 64) < 64 && p[0] != '\0', "a name function returned %s",
                    p == nullptr ? "NULL" : "an empty or unterminated string");
    }
    if (defined_status(code)) SW_FUZZ_CHECK(std::strcmp(s[0], "unknown") != 0, "sw_status_name(%d) unknown", code);
  }

  ByteReader& in_;
  sw_controller* c_ = nullptr;
  sw_sensors frame_{};
  bool ready_ = false;
  bool estopped_ = false;
  Expected expected_;
  int32_t last_rc_ = 100;  // for the verbose trace
  std::uint32_t last_faults_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  Session session(in);
  session.run();
  return 0;
}
