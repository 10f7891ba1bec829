/* steepwalk fault bits: the vocabulary that the safety monitor, the whole-body controller, the tick and the C ABI
 * share. Plain C with no dependencies, so that every module of the core can use the bits without
 * including the C ABI's header (steepwalk.h includes this one).
 *
 * A bit value never changes meaning; a new bit is an addition at the next free index, together with a new
 * SW_NUM_FAULT_BITS and therefore a new SW_ABI_VERSION (sw_counters.fault_ticks has one entry per bit).
 */
#ifndef STEEPWALK_FAULTS_H
#define STEEPWALK_FAULTS_H

/** Fault bits of sw_command.faults (and indices into sw_counters.fault_ticks: bit k counts at index k).
 * Severity actions (the safety monitor, docs/safety.md): SW_OK continue → SW_DEGRADED hold stance, gait halted →
 * SW_SAFE_STOP with SW_FAULT_DAMPING, phase SW_PHASE_SAFE: joint damping only, leaves by itself when its condition
 * has cleared → SW_SAFE_STOP with SW_FAULT_LATCHED: damping only until sw_clear_faults. */
#define SW_FAULT_SENSOR_NONFINITE (1u << 0)  /**< a sensor value is NaN or infinite */
#define SW_FAULT_SENSOR_RANGE (1u << 1)      /**< a sensor value is outside its physical range (non-unit quat, ...) */
#define SW_FAULT_SENSOR_TIME (1u << 2)       /**< sensor time stale (repeated) or going backwards, or a gap */
#define SW_FAULT_JOINT_LIMIT (1u << 3)       /**< a joint beyond its limit (plus margin) */
#define SW_FAULT_ATTITUDE (1u << 4)          /**< base roll or pitch beyond the configured bound */
#define SW_FAULT_TORQUE_SATURATION (1u << 5) /**< a joint clamped to its torque limit for too long */
#define SW_FAULT_QP (1u << 6)                /**< the GRF QP did not certify: fallback forces this tick */
#define SW_FAULT_WRENCH_RESIDUAL (1u << 7)   /**< |A f - b| stayed large: the terrain cannot hold the robot */
#define SW_FAULT_FOOT_SLIP (1u << 8)         /**< a stance foot is estimated to slide */
#define SW_FAULT_CONTACT_LOSS (1u << 9)      /**< a stance foot lost contact unexpectedly */
#define SW_FAULT_NO_GROUND (1u << 10)        /**< a swing foot reached its search limit without finding ground */
#define SW_FAULT_DAMPING (1u << 11)          /**< damping-only torques (SW_SAFE_STOP, SW_PHASE_SAFE) */
#define SW_FAULT_LATCHED (1u << 12)          /**< safe stop latched until sw_clear_faults */
#define SW_FAULT_ESTOP (1u << 13)            /**< sw_estop was called */
#define SW_FAULT_INVALID_INPUT (1u << 14)    /**< the call's arguments were rejected (see the return status) */
#define SW_FAULT_NOT_READY (1u << 15)        /**< no valid terrain yet (sw_set_terrain): damping-only torques */
#define SW_FAULT_TORQUE_CLAMPED (1u << 16)   /**< informational: a joint was clamped to its torque limit this tick */
#define SW_FAULT_HALT (1u << 17)             /**< the gait is halted, holding stance */
#define SW_FAULT_REFERENCE (1u << 18)        /**< a stance or swing reference was unreachable (IK) */
#define SW_FAULT_NO_STANCE (1u << 19)        /**< no foot in stance */
#define SW_NUM_FAULT_BITS 20

#endif /* STEEPWALK_FAULTS_H */
