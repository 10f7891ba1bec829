/* steepwalk C ABI: the whole-body controller of Focchi et al. 2017 (motion control, Sec. 2, 5.3, 5.4; motion
 * generation, Sec. 3) behind plain C types, so that any host (our simulator, the HyQ hardware adapter, another
 * simulator) can run it at 1 kHz from raw sensor readings.
 *
 * Plain C with no dependencies: a simulator may include it for its types alone. Only `sw_*` symbols are exported.
 * The functions are implemented by the library steepwalk::steepwalk (issue 3), which is not in the tree yet: today
 * the simulator uses the types only.
 *
 * Conventions: leg order LF, RF, LH, RH; joints per leg HAA, HFE, KFE; signs and zeros of the hyq-description URDF.
 * World frame: z up, gravity -z. Base frame: x forward, y left, z up. SI units throughout.
 */
#ifndef STEEPWALK_STEEPWALK_H
#define STEEPWALK_STEEPWALK_H

#include <stddef.h>
#include <stdint.h>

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

typedef struct sw_controller sw_controller;

int32_t sw_abi_version(void);
sw_controller* sw_create(const char* config_path /* NULL: built-in defaults */, char* error, size_t error_len);
void sw_destroy(sw_controller* c);
int32_t sw_set_terrain(sw_controller* c, const sw_terrain* t);
int32_t sw_walk(sw_controller* c,
                double distance_m); /* walk forward (+x of the heading at start) this far, then stand */
int32_t sw_step(sw_controller* c, const sw_sensors* s, sw_command* out); /* call at 1 kHz */
int32_t sw_get_telemetry(const sw_controller* c, sw_telemetry* out);
const char* sw_status_name(int32_t status);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* STEEPWALK_STEEPWALK_H */
