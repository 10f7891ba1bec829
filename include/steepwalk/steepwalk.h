/* steepwalk C ABI: the whole-body controller of Focchi et al. 2017 (motion control, Sec. 2, 5.3, 5.4; motion
 * generation, Sec. 3) behind plain C types, so that any host (our simulator, the HyQ hardware adapter, another
 * simulator) can run it at 1 kHz from raw sensor readings.
 *
 * Plain C with no dependencies: a simulator may include it for its types alone. The functions are implemented by
 * the shared library steepwalk::steepwalk (libsteepwalk.so.1), which exports only `sw_*` symbols.
 *
 * Threads and real time: sw_step, sw_get_telemetry, sw_get_telemetry_ext, sw_get_counters, sw_get_grf_record,
 * sw_get_step_plan, sw_set_terrain, sw_walk, sw_estop and sw_clear_faults are real-time safe (no allocation, no locks,
 * no system calls, bounded time) and must all be called from one thread, the control thread (the controller is not
 * internally synchronised). sw_create and sw_destroy allocate and may read a file: call them outside the control loop.
 * sw_abi_version, sw_status_name, sw_phase_name and sw_fault_name are pure and may be called from any thread.
 *
 * Conventions: leg order LF, RF, LH, RH; joints per leg HAA, HFE, KFE; signs and zeros of the hyq-description URDF.
 * World frame: z up, gravity -z. Base frame: x forward, y left, z up. SI units throughout.
 *
 * Defaults: sw_create(NULL) (or an empty configuration) gives the controller that the acceptance walks prove
 * (docs/configuration.md); `preset: paper` gives the paper's choices instead.
 *
 * ABI stability (SW-ABI-031). SW_ABI_VERSION names the binary interface; sw_abi_version() returns the library's.
 *   - Additive, same version: a new function; a new enumerator or fault bit name whose value was unused before AND
 *     that changes no struct (fault bits below SW_NUM_FAULT_BITS are all used, so a new bit is not additive); a
 *     new configuration key or section (older files keep loading, with the same meaning).
 *   - Breaking, SW_ABI_VERSION + 1 and the SONAME libsteepwalk.so.<version>: any change of a struct's size or
 *     field order or type (a new field, SW_NUM_FAULT_BITS), of a function's signature, of an existing value's
 *     meaning (status, phase, fault bit), or a removed function; a changed default of the configuration is
 *     announced in the release notes and keeps the version only when the tested configuration changes with it.
 * A host checks sw_abi_version() == SW_ABI_VERSION at start-up and refuses to run on a mismatch.
 */
#ifndef STEEPWALK_STEEPWALK_H
#define STEEPWALK_STEEPWALK_H

#include <stddef.h>
#include <stdint.h>

#include <steepwalk/faults.h> /* SW_FAULT_* bits of sw_command.faults, SW_NUM_FAULT_BITS */

#ifdef __cplusplus
extern "C" {
#endif

#define SW_ABI_VERSION 1

/** Outcome of a call. Negative values are errors of the call itself. */
typedef enum sw_status {
  SW_OK = 0,                    /**< nominal */
  SW_DEGRADED = 1,              /**< holding stance, gait halted (e.g. QP fallback in use) */
  SW_SAFE_STOP = 2,             /**< damping only or latched safe stop; see sw_command.faults */
  SW_ERR_INVALID_ARGUMENT = -1, /**< NULL pointer, non-finite or out-of-range input */
  SW_ERR_NOT_READY = -2         /**< e.g. sw_step before sw_set_terrain succeeded */
} sw_status;

/** Phase of the static walk (Sec. 3, Fig. 4). */
typedef enum sw_phase {
  SW_PHASE_STAND = 0,
  SW_PHASE_MOVE_COM = 1,
  SW_PHASE_UNLOAD = 2,
  SW_PHASE_SWING = 3,
  SW_PHASE_LOAD = 4,
  SW_PHASE_SAFE = 5
} sw_phase;

/** One frame of the robot's sensors. */
typedef struct sw_sensors {
  double time_s; /**< monotonic */
  double q_rad[12];
  double qd_rad_s[12];
  double tau_Nm[12];        /**< measured joint torques */
  double base_quat_wxyz[4]; /**< IMU orientation of the base frame in the world frame */
  double base_gyro_B[3];    /**< rad/s, base frame */
  double base_acc_B[3];     /**< m/s^2 specific force, base frame */
} sw_sensors;

/** What the controller assumes about the terrain. */
typedef struct sw_terrain {
  double normal_W[4][3]; /**< surface normal assumed under each foot, unit, world frame */
  double mu;             /**< friction coefficient the controller assumes */
} sw_terrain;

/** The controller's output for one tick. */
typedef struct sw_command {
  double tau_Nm[12];
  int32_t status;    /**< sw_status */
  int32_t phase;     /**< sw_phase */
  int32_t swing_leg; /**< 0..3 or -1 */
  uint32_t faults;   /**< fault flag bits */
} sw_command;

/** Estimates and internals for logging. */
typedef struct sw_telemetry {
  double base_pos_W[3]; /**< estimated */
  double base_vel_W[3];
  double com_des_W[3];
  double grf_des_W[4][3];
  double grf_est_W[4][3];
  double qp_kkt_residual;
  int32_t qp_status;
  int32_t qp_iterations;
  double distance_walked_m; /**< estimated forward progress */
} sw_telemetry;

/** Running totals since sw_create. */
typedef struct sw_counters {
  uint64_t steps;     /**< sw_step calls */
  uint64_t status_ok; /**< sw_step returns by status */
  uint64_t status_degraded;
  uint64_t status_safe_stop;
  uint64_t status_invalid_argument;
  uint64_t status_not_ready;
  uint64_t qp_solves;
  uint64_t qp_fallbacks;
  uint64_t terrain_rejected;               /**< sw_set_terrain calls that returned an error */
  uint64_t fault_ticks[SW_NUM_FAULT_BITS]; /**< sw_step calls with fault bit k set */
} sw_counters;

/** More internals: the torque split of eq. 9-10, contacts, cones. */
typedef struct sw_telemetry_ext {
  double tau_ff_Nm[12];       /**< feed-forward torques (eq. 9; gravity torques on the swing leg) */
  double tau_pd_Nm[12];       /**< joint PD torques (eq. 10) */
  double tau_max_Nm[12];      /**< torque limits used by the clamp */
  double q_ref_rad[12];       /**< PD references */
  int32_t contact_est[4];     /**< estimated contact state per foot (1 = contact) */
  int32_t stance[4];          /**< legs the controller treats as stance */
  double cone_margin_N[4];    /**< smallest row slack of each stance force in its pyramid and bounds */
  double f_max_N[4];          /**< normal-force upper bound per leg this tick (the gait ramps it) */
  double wrench_des[6];       /**< b of eq. 6 (N; N m about the CoM), world frame */
  double wrench_residual;     /**< |A f - b| of the applied forces */
  double com_est_W[3];        /**< estimated CoM */
  double base_rpy_rad[3];     /**< roll, pitch, yaw from the IMU orientation */
  double swing_foot_des_W[3]; /**< swing-foot reference (zero when no leg swings) */
  double time_s;              /**< sensor time of the last accepted sw_step */
} sw_telemetry_ext;

/** The GRF QP of the last controlled tick as it was certified (SW-ABI-040): every contact's force and the rows it
 * was certified against (friction pyramid |f·t_k| <= mu_row (f·n), k = 1, 2; f_min <= f·n <= f_max), so that a
 * verifier can recheck each force on these numbers. On the ticks between reduced-rate WBC updates: the last solve. */
typedef struct sw_grf_record {
  int32_t certified;       /**< the applied forces are this QP's certified answer (not a fallback) */
  int32_t num_contacts;    /**< 0..4 */
  int32_t leg[4];          /**< leg of each contact (LF, RF, LH, RH = 0..3); -1 beyond num_contacts */
  double force_W[4][3];    /**< the QP's forces, N */
  double normal_W[4][3];   /**< the surface normals of the rows */
  double tangent1_W[4][3]; /**< the pyramid's tangents (t1 along the walking direction, t2 = n x t1) */
  double tangent2_W[4][3];
  double mu_row[4];  /**< mu' of the pyramid rows (mu, or mu / sqrt 2 for the inscribed pyramid) */
  double f_min_N[4]; /**< normal-force bounds of the rows, N */
  double f_max_N[4];
  int32_t diamond;      /**< 1: the diamond pyramid |f·t1| + |f·t2| <= mu_row (f·n); 0: the square one above */
  double kkt_tolerance; /**< the tolerance the certificate holds to (row violation <= tol (1 + max(|f|, |C||f|))) */
  double kkt_residual;  /**< the certificate's residual of this answer */
} sw_grf_record;

/** The latest move-CoM target of the static walk and what it was planned from (SW-ABI-041): the three stance
 * contact points, the target, the support region, and the margins the planner claims for the target. sequence
 * counts the targets since sw_create (0: none yet); a host that logs the record when sequence changes logs every
 * target. */
typedef struct sw_step_plan {
  uint64_t sequence;
  int32_t swing_leg; /**< the leg the target prepares to lift */
  int32_t stance_leg[3];
  double stance_p_W[3][3];   /**< contact points (foot centre - r n), m */
  double com_target_W[3];    /**< the target (z: the reach-limited height) */
  double stability_margin_m; /**< d of Fig. 10 (configuration) */
  double triangle_margin_m;  /**< claimed: the target's distance inside the projected stance triangle */
  double region_margin_m;    /**< claimed: its distance inside the support region (-inf: no region) */
  int32_t region_valid;
  int32_t num_region_vertices;    /**< 0..32 */
  double region_vertex_xy[32][2]; /**< the support region, counter-clockwise, m */
} sw_step_plan;

typedef struct sw_controller sw_controller;

int32_t sw_abi_version(void);
/** Create a controller from the YAML configuration file at config_path (NULL: the built-in defaults, the tested
 * configuration). NULL on failure, with the message (naming the file, section, key and value) in error. */
sw_controller* sw_create(const char* config_path, char* error, size_t error_len);
void sw_destroy(sw_controller* c);
int32_t sw_set_terrain(sw_controller* c, const sw_terrain* t);
int32_t sw_walk(sw_controller* c,
                double distance_m); /* walk forward (+x of the heading at start) this far, then stand */
int32_t sw_step(sw_controller* c, const sw_sensors* s, sw_command* out); /* call at 1 kHz */
int32_t sw_get_telemetry(const sw_controller* c, sw_telemetry* out);
const char* sw_status_name(int32_t status);

/* ---- additions (same SW_ABI_VERSION) ---- */
/** "stand", "move_com", "unload", "swing", "load", "safe"; "unknown" otherwise. */
const char* sw_phase_name(int32_t phase);
/** Name of one SW_FAULT_* bit ("sensor_nonfinite", ...); "unknown" for anything else. */
const char* sw_fault_name(uint32_t bit);
/** Emergency stop: latch the safe stop (damping only) until sw_clear_faults. */
int32_t sw_estop(sw_controller* c);
/** Clear a latched safe stop and the gait halt. SW_OK if cleared; SW_ERR_NOT_READY if the condition that caused it
 * still holds (nothing cleared). The controller restarts standing, re-initialising its estimator on the next
 * sw_step as after sw_set_terrain. */
int32_t sw_clear_faults(sw_controller* c);
int32_t sw_get_counters(const sw_controller* c, sw_counters* out);
int32_t sw_get_telemetry_ext(const sw_controller* c, sw_telemetry_ext* out);
/** As sw_create, from the configuration's text (a YAML document; NULL or "" the defaults): a host that builds its
 * configuration in memory writes no file. */
sw_controller* sw_create_from_yaml(const char* config_yaml, char* error, size_t error_len);
/** The GRF QP of the last controlled tick (sw_grf_record). Real-time safe. */
int32_t sw_get_grf_record(const sw_controller* c, sw_grf_record* out);
/** The latest move-CoM target and its plan (sw_step_plan). Real-time safe. */
int32_t sw_get_step_plan(const sw_controller* c, sw_step_plan* out);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* STEEPWALK_STEEPWALK_H */
